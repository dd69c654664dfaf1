#include "sphcast/geometry/cad.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/gmsh_mesher.hpp"
#include "sphcast/geometry/mesh_repair.hpp"
#include "sphcast/geometry/stl.hpp"

namespace sphcast {
namespace {

enum class CadFormat { occ, stl, unsupported };

CadFormat format_of(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* e : {".step", ".stp", ".iges", ".igs", ".brep", ".brp"})
        if (ext == e) return CadFormat::occ;
    return ext == ".stl" ? CadFormat::stl : CadFormat::unsupported;
}

std::string mm(const Vec3d& x) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f) mm", x[0] * 1e3, x[1] * 1e3, x[2] * 1e3);
    return buf;
}

void scale_vertices(SurfaceMesh& m, double scale) {
    for (Vec3d& x : m.vertices) x *= scale;
}

void require_closed(const SurfaceMesh& m, const std::filesystem::path& file, const CadOptions& o) {
    std::size_t total = 0;
    const auto bad = m.bad_edges(5, &total);
    if (total == 0) return;
    std::string where;
    for (const BadEdge& e : bad)
        where += "\n  " + std::string(e.uses == 1 ? "open" : "shared by " + std::to_string(e.uses) + " triangles") +
                 " edge at " + mm((e.a + e.b) * 0.5);
    throw InputError(file.string() + ": the surface is not closed: " + std::to_string(total) +
                     " edges are not shared by exactly two triangles; first ones:" + where +
                     "\nclose the gaps in CAD, or weld nearby vertices with a larger weld tolerance (now " +
                     std::to_string(o.weld_tolerance * 1e3) + " mm)");
}

void require_volume(const SurfaceMesh& m, const std::filesystem::path& file) {
    const Vec3d ext = m.bounds().size();
    const double box = ext[0] * ext[1] * ext[2];
    if (!(m.volume() > 1e-9 * box) || box <= 0)
        throw InputError(file.string() + ": the surface encloses no volume (a flat or inside-out shell); export the die cavity as a solid");
}

}  // namespace

std::string supported_cad_extensions() { return ".step, .stp, .iges, .igs, .brep, .brp, .stl"; }

SurfaceMesh read_cad(const std::filesystem::path& file, const CadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(file.string() + ": CAD file not found (or not a regular file)");
    const CadFormat format = format_of(file);
    if (format == CadFormat::unsupported)
        throw InputError(file.string() + ": unsupported CAD file extension '" + file.extension().string() +
                         "'; supported: " + supported_cad_extensions());
    if (!(options.scale > 0)) throw InputError(file.string() + ": the CAD scale must be positive (metres per file unit)");
    SurfaceMesh m = format == CadFormat::stl ? read_stl(file) : mesh_cad_with_gmsh(file, options.mesh_size / options.scale);
    scale_vertices(m, options.scale);
    weld_vertices(m, options.weld_tolerance);
    require_closed(m, file, options);
    try {
        m.orient_outward();
    } catch (const InputError& e) {
        throw InputError(file.string() + ": " + e.what());
    }
    require_volume(m, file);
    if (format == CadFormat::stl) refine_edges(m, options.mesh_size);
    return m;
}

}  // namespace sphcast
