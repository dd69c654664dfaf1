#include "sphcast/geometry/feature_edges.hpp"

#include <cmath>
#include <numbers>

#include "sphcast/geometry/edge_table.hpp"

namespace sphcast {

std::vector<std::vector<Vec3d>> feature_edges(const SurfaceMesh& mesh, double min_angle_degrees) {
    // Each undirected edge with the triangles on either side, adjacent in one sorted list.
    const std::vector<EdgeUse> uses = sorted_edge_uses(mesh.triangles);
    const double cos_limit = std::cos(min_angle_degrees * std::numbers::pi / 180.0);
    std::vector<std::vector<Vec3d>> edges;
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
        const bool fold = j - i != 2 || dot(mesh.face_normal(uses[i].triangle), mesh.face_normal(uses[i + 1].triangle)) < cos_limit;
        if (fold) edges.push_back({mesh.vertices[uses[i].key >> 32], mesh.vertices[uses[i].key & 0xFFFFFFFFu]});
    });
    return edges;
}

}  // namespace sphcast
