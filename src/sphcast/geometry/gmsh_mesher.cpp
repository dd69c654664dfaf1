#include "sphcast/geometry/gmsh_mesher.hpp"

#include <gmsh.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/gmsh_session.hpp"

namespace sphcast {
namespace {

void import_and_mesh(const std::filesystem::path& file, double mesh_size) {
    gmsh::model::add("die");
    gmsh::vectorpair shapes;
    gmsh::model::occ::importShapes(file.string(), shapes, true);
    gmsh::model::occ::synchronize();
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    if (surfaces.empty())
        throw InputError(file.string() + ": the CAD file holds no surfaces (only points or curves?); export the die as a solid");
    if (mesh_size > 0) {
        gmsh::option::setNumber("Mesh.MeshSizeMax", mesh_size);
        gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
    }
    gmsh::model::mesh::generate(2);
}

SurfaceMesh collect_triangles() {
    std::vector<std::size_t> tags;
    std::vector<double> xyz, param;
    gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, false, false);
    std::size_t top = 0;
    for (std::size_t t : tags) top = std::max(top, t);
    std::vector<std::uint32_t> index(top + 1, UINT32_MAX);
    SurfaceMesh m;
    m.vertices.reserve(tags.size());
    for (std::size_t n = 0; n < tags.size(); ++n) {
        index[tags[n]] = std::uint32_t(n);
        m.vertices.push_back({{xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]}});
    }
    const int three_node_triangle = 2;
    std::vector<std::size_t> elements, nodes;
    gmsh::model::mesh::getElementsByType(three_node_triangle, elements, nodes);
    m.triangles.reserve(elements.size());
    for (std::size_t e = 0; e < elements.size(); ++e)
        m.triangles.push_back({index[nodes[3 * e]], index[nodes[3 * e + 1]], index[nodes[3 * e + 2]]});
    return m;
}

}  // namespace

SurfaceMesh mesh_cad_with_gmsh(const std::filesystem::path& file, double mesh_size) {
    GmshSession session;
    try {
        import_and_mesh(file, mesh_size);
        SurfaceMesh m = collect_triangles();
        if (m.triangles.empty()) throw InputError(file.string() + ": gmsh produced no surface triangles for the CAD model");
        return m;
    } catch (const std::string& gmsh_error) {  // the gmsh 4.x API throws its last error message as a string
        throw InputError(file.string() + ": gmsh (OpenCASCADE) could not read or mesh the CAD file: " + gmsh_error);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(file.string() + ": gmsh (OpenCASCADE) failed on the CAD file: " + e.what());
    }
}

}  // namespace sphcast
