#pragma once
// Surface mesh of a CAD file (STEP, IGES, BREP) by gmsh's OpenCASCADE kernel, in file units.
#include <filesystem>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

// Triangles of every surface of the model with edges of about `mesh_size` file units
// (0: gmsh's default). Throws InputError when gmsh cannot read or mesh the file.
SurfaceMesh mesh_cad_with_gmsh(const std::filesystem::path& file, double mesh_size);

}  // namespace sphcast
