#pragma once
// The die's outline for pictures: mesh edges where the surface folds by more than an angle
// (the visible edges of a CAD part), as two-point polylines.
#include <vector>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

std::vector<std::vector<Vec3d>> feature_edges(const SurfaceMesh& mesh, double min_angle_degrees = 30.0);

}  // namespace sphcast
