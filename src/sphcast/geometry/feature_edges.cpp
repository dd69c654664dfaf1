#include "sphcast/geometry/feature_edges.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace sphcast {

std::vector<std::vector<Vec3d>> feature_edges(const SurfaceMesh& mesh, double min_angle_degrees) {
    // Each undirected edge with the triangles on either side.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> faces_of;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
            faces_of[{std::min(a, b), std::max(a, b)}].push_back(t);
        }
    const double cos_limit = std::cos(min_angle_degrees * std::numbers::pi / 180.0);
    std::vector<std::vector<Vec3d>> edges;
    for (const auto& [edge, faces] : faces_of) {
        const bool fold = faces.size() != 2 || dot(mesh.face_normal(faces[0]), mesh.face_normal(faces[1])) < cos_limit;
        if (fold) edges.push_back({mesh.vertices[edge.first], mesh.vertices[edge.second]});
    }
    return edges;
}

}  // namespace sphcast
