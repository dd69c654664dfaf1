#pragma once
// Wall particles of a 3D die from its surface mesh: layer 0 on the surface, layers
// k = 1 .. rows-1 on the offset surface k dp outside the cavity (around convex edges and
// corners too), thinned so that no two particles are closer than dp/2. An optional inlet
// patch cuts an opening in the walls and gets a feeding duct behind it.
#include <cstddef>
#include <optional>
#include <vector>

#include "sphcast/geometry/inlet_patch.hpp"
#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

struct SurfaceWallOptions {
    double spacing = 0;                   // dp, metres
    int rows = 3;                         // wall layers, the first on the surface
    std::optional<InletPatch3D> inlet;    // opening in the walls
    double duct_length = 0;               // walled duct behind the inlet, metres (0: none)
};

// Wall particle positions with their unit normal into the fluid, depth behind the wall
// surface and layer (0 on the surface; duct walls count from their own surface).
struct WallPoints {
    std::vector<Vec3d> position, normal;
    std::vector<double> depth;
    std::vector<int> layer;
    std::size_t size() const { return position.size(); }
};

// Deterministic: the same mesh and options give the same points in the same order.
WallPoints surface_wall_points(const SurfaceMesh& mesh, const SurfaceWallOptions& options);


}  // namespace sphcast
