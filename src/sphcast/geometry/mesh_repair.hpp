#pragma once
// Clean-up of triangle soups from STL files and mesh generators.
#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

// Merges vertices closer than `tolerance` (0: only identical coordinates), renumbers the
// triangles and drops those that collapse to a line or a point.
void weld_vertices(SurfaceMesh& mesh, double tolerance);

// Splits triangles until no edge is longer than `max_edge`: each pass halves every
// edge that is too long, with the same midpoint for both triangles on it, so a closed
// surface stays closed and keeps its orientation.
void refine_edges(SurfaceMesh& mesh, double max_edge);

}  // namespace sphcast
