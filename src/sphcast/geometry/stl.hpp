#pragma once
// STL reader, ASCII and binary, as a triangle soup: three fresh vertices per facet, in
// the file's units. The facet normals in the file are ignored (often wrong or zero);
// orientation comes from the vertex order and SurfaceMesh::orient_outward.
#include <filesystem>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

// Binary when the size is exactly 84 + 50 n bytes for the n facets its header announces
// (some binary files also start with "solid"), ASCII otherwise. Throws InputError.
SurfaceMesh read_stl(const std::filesystem::path& file);

}  // namespace sphcast
