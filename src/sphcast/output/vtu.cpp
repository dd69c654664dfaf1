#include "sphcast/output/vtu.hpp"

#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/vtk_appended.hpp"

namespace sphcast {

namespace {

constexpr std::uint8_t vtk_vertex = 1;

// A short field would make VTK read past its block into the next array.
template <typename T>
const std::vector<T>& checked(const std::vector<T>& field, std::size_t n, const char* name) {
    if (field.size() != n)
        throw std::logic_error(std::string("vtu: field '") + name + "' has " + std::to_string(field.size()) +
                               " entries for " + std::to_string(n) + " particles");
    return field;
}

template <int D>
std::vector<float> padded_xyz(const std::vector<Vec<D>>& v, std::size_t n, const char* name) {
    checked(v, n, name);
    std::vector<float> xyz(3 * n, 0.0f);
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < D; ++a) xyz[3 * i + a] = v[i][a];
    return xyz;
}

template <typename T>
std::vector<T> counting(std::size_t n, T first) {
    std::vector<T> v(n);
    std::iota(v.begin(), v.end(), first);
    return v;
}

std::vector<std::uint8_t> kind_codes(const std::vector<Kind>& kind) {
    std::vector<std::uint8_t> codes(kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i) codes[i] = static_cast<std::uint8_t>(kind[i]);
    return codes;
}

}  // namespace

template <int D>
std::string vtu_document(const ParticleSet<D>& p, double time) {
    const std::size_t n = p.size();
    const std::string count = std::to_string(n);
    AppendedData data;

    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "<UnstructuredGrid>\n<FieldData>\n";
    xml += data.array("TimeValue", 1, std::vector<double>{time});
    xml += "</FieldData>\n<Piece NumberOfPoints=\"" + count + "\" NumberOfCells=\"" + count + "\">\n";
    xml += "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
    xml += data.array("velocity", 3, padded_xyz<D>(p.velocity, n, "velocity"));
    xml += data.array("pressure", 1, checked(p.pressure, n, "pressure"));
    xml += data.array("density", 1, checked(p.density, n, "density"));
    xml += data.array("mass", 1, checked(p.mass, n, "mass"));
    xml += data.array("kind", 1, kind_codes(checked(p.kind, n, "kind")));
    xml += data.array("id", 1, checked(p.id, n, "id"));
    xml += "</PointData>\n<Points>\n";
    xml += data.array("Points", 3, padded_xyz<D>(p.position, n, "position"));
    xml += "</Points>\n<Cells>\n";
    xml += data.array("connectivity", 1, counting<std::int64_t>(n, 0));
    xml += data.array("offsets", 1, counting<std::int64_t>(n, 1));
    xml += data.array("types", 1, std::vector<std::uint8_t>(n, vtk_vertex));
    xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    xml += data.bytes();
    xml += "\n</AppendedData>\n</VTKFile>\n";
    return xml;
}

template <int D>
void write_vtu(const std::filesystem::path& path, const ParticleSet<D>& p, double time) {
    write_file_atomic(path, vtu_document(p, time));
}

template std::string vtu_document<2>(const ParticleSet<2>&, double);
template std::string vtu_document<3>(const ParticleSet<3>&, double);
template void write_vtu<2>(const std::filesystem::path&, const ParticleSet<2>&, double);
template void write_vtu<3>(const std::filesystem::path&, const ParticleSet<3>&, double);

}  // namespace sphcast
