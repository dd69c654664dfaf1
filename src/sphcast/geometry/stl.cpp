#include "sphcast/geometry/stl.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

std::string read_all(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open the file for reading");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool looks_binary(const std::string& bytes) {
    if (bytes.size() < 84) return false;
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    return bytes.size() == 84 + 50 * std::uint64_t(n);
}

SurfaceMesh parse_binary(const std::string& bytes) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    SurfaceMesh m;
    m.vertices.reserve(3 * std::size_t(n));
    m.triangles.reserve(n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const char* rec = bytes.data() + 84 + 50 * std::size_t(t) + 12;  // skip the facet normal
        for (int k = 0; k < 3; ++k) {
            float xyz[3];
            std::memcpy(xyz, rec + 12 * k, 12);
            m.vertices.push_back({{xyz[0], xyz[1], xyz[2]}});
        }
        m.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
    return m;
}

SurfaceMesh parse_ascii(const std::string& bytes, const std::filesystem::path& file) {
    std::istringstream in(bytes);
    std::string word;
    if (!(in >> word) || word != "solid")
        throw InputError(file.string() + ": not an STL file (neither binary nor starting with 'solid')");
    SurfaceMesh m;
    int corners = 0;
    while (in >> word) {
        if (word == "vertex") {
            Vec3d x;
            if (!(in >> x[0] >> x[1] >> x[2]))
                throw InputError(file.string() + ": STL vertex " + std::to_string(m.vertices.size() + 1) +
                                 " does not have three numbers");
            m.vertices.push_back(x);
            ++corners;
        } else if (word == "endfacet") {
            if (corners != 3)
                throw InputError(file.string() + ": STL facet " + std::to_string(m.triangles.size() + 1) + " has " +
                                 std::to_string(corners) + " vertices, expected 3");
            const auto v = std::uint32_t(m.vertices.size());
            m.triangles.push_back({v - 3, v - 2, v - 1});
            corners = 0;
        }
    }
    if (corners != 0) throw InputError(file.string() + ": STL file ends inside a facet (truncated?)");
    return m;
}

// Binary files can hold NaN and infinity, which nothing downstream can order or measure.
void require_finite(const SurfaceMesh& m, const std::filesystem::path& file) {
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(m.vertices[i][a]))
                throw InputError(file.string() + ": STL vertex " + std::to_string(i + 1) +
                                 " has a coordinate that is not a finite number; the file is damaged");
}

}  // namespace

SurfaceMesh read_stl(const std::filesystem::path& file) {
    const std::string bytes = read_all(file);
    SurfaceMesh m = looks_binary(bytes) ? parse_binary(bytes) : parse_ascii(bytes, file);
    if (m.triangles.empty()) throw InputError(file.string() + ": the STL file has no triangles");
    require_finite(m, file);
    return m;
}

}  // namespace sphcast
