#pragma once
// Acceleration structures behind SurfaceMesh::inside and SurfaceMesh::nearest:
// per ray direction, triangles binned on a 2D grid in the plane across the ray; for
// nearest points, triangles binned on a 3D grid searched in growing shells.
#include <array>
#include <cstdint>
#include <vector>

#include "sphcast/geometry/surface_mesh.hpp"
#include "sphcast/geometry/triangle.hpp"

namespace sphcast {

// Triangles binned on a regular 2D or 3D grid, in compressed rows: the triangles of
// cell c are items[start[c] .. start[c + 1]).
struct TriangleBins {
    std::vector<std::uint32_t> start, items;
};

// Ray casting along one direction w: vertices in the frame (u, v, w) and bins over (u, v).
struct RayFrame {
    Vec3d u, v, w;
    std::vector<Vec3d> local;  // vertices in (u, v, w) coordinates
    double lo_u = 0, lo_v = 0, cell = 1;
    int nu = 1, nv = 1;
    TriangleBins bins;
    // Signed crossings of the ray from p along +w: +1 where it leaves through a face, -1 where it enters.
    int crossings(const SurfaceMesh& mesh, const Vec3d& p) const;
};

class SurfaceIndex {
public:
    explicit SurfaceIndex(const SurfaceMesh& mesh);
    bool inside(const Vec3d& p) const;
    NearestPoint nearest(const Vec3d& p) const;

private:
    const SurfaceMesh& mesh_;
    std::array<RayFrame, 3> rays_;
    // 3D bins for the nearest-point search.
    Vec3d lo_;
    double cell_ = 1;
    std::array<int, 3> n_{1, 1, 1};
    TriangleBins bins_;
    // Outward pseudo-normals: per vertex (angle-weighted) and per triangle edge (mean of the two faces).
    std::vector<Vec3d> vertex_normal_;
    std::vector<std::array<Vec3d, 3>> edge_normal_;

    void build_nearest_bins();
    void build_pseudo_normals();
    Vec3d feature_normal(std::uint32_t t, const TrianglePoint& q) const;
};

}  // namespace sphcast
