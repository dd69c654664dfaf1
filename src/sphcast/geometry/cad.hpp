#pragma once
// Die geometry from CAD: STEP, IGES and BREP through gmsh's OpenCASCADE kernel (meshed
// with gmsh), STL read directly. The result is a closed, outward-oriented SurfaceMesh in metres.
#include <filesystem>
#include <string>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

struct CadOptions {
    double scale = 0.001;        // metres per file unit (CAD files are usually in mm)
    double mesh_size = 0;        // target triangle edge in metres (tie it to dp); 0: gmsh's default, STL as is
    double weld_tolerance = 0;   // metres; vertices closer than this are merged (0: identical ones only)
};

// Throws InputError naming the file when it is missing or unreadable, has an unsupported
// extension, does not parse, is not a closed surface (lists up to five open edges) or
// encloses no volume. Must not be called while the caller holds its own gmsh session:
// it initialises and finalises gmsh itself.
SurfaceMesh read_cad(const std::filesystem::path& file, const CadOptions& options);

// Extensions read_cad accepts, for messages: ".step, .stp, ...".
std::string supported_cad_extensions();

}  // namespace sphcast
