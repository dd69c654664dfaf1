#pragma once
// Wall particles of a 3D die from its surface mesh: layer k = 0 .. rows-1 at depth offset +
// k dp outside the cavity, at about one particle per dp^2 of each layer. Each layer is a square
// lattice of spacing dp on every flat patch, with points dp apart along the sharp edges and at
// the corners: on the first layer one per point of an edge or corner, moved out along its mean
// normal; behind it arcs round the convex edges, creases in the concave ones. The gaps these
// leave between patches, round edges and corners and on curved faces are filled so that no
// point of a layer is more than about 0.72 dp from one of its particles, while no two particles
// of a layer are closer than 0.71 dp (of two layers, dp/2). An optional inlet patch cuts an
// opening in the walls and gets a feeding duct behind it.
#include <cstddef>
#include <optional>
#include <vector>

#include "sphcast/geometry/inlet_patch.hpp"
#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

struct SurfaceWallOptions {
    double spacing = 0;                   // dp, metres
    int rows = 3;                         // wall layers
    std::optional<InletPatch3D> inlet;    // opening in the walls
    double duct_length = 0;               // walled duct behind the inlet, metres (0: none)
    double offset = 0;                    // depth of the first layer behind the surface, metres (0: on it)
};

// Wall particle positions with their unit normal into the fluid, depth behind the wall
// surface and layer (duct walls count from their own surface).
struct WallPoints {
    std::vector<Vec3d> position, normal;
    std::vector<double> depth;
    std::vector<int> layer;
    std::size_t size() const { return position.size(); }
};

// Deterministic: the same mesh and options give the same points in the same order.
WallPoints surface_wall_points(const SurfaceMesh& mesh, const SurfaceWallOptions& options);

}  // namespace sphcast
