#include "stl_target.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <limits>

#include "mutator.hpp"
#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/stl.hpp"

namespace sphcast::fuzz {
namespace {

using Corner = std::array<float, 3>;
using Facet = std::array<Corner, 3>;

std::vector<Facet> cube_facets() {
    // Each face as two triangles, counter-clockwise seen from outside.
    const std::array<std::array<Corner, 4>, 6> faces = {{
        {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}}, {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}},
        {{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}, {{{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}}},
        {{{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}}, {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}}}};
    std::vector<Facet> out;
    for (const auto& q : faces) {
        out.push_back({q[0], q[1], q[2]});
        out.push_back({q[0], q[2], q[3]});
    }
    return out;
}

template <typename T>
void put(std::string& bytes, std::size_t at, T value) {
    if (at + sizeof value <= bytes.size()) std::memcpy(bytes.data() + at, &value, sizeof value);
}

std::uint32_t facet_count(const std::string& bytes) {
    std::uint32_t n = 0;
    if (bytes.size() >= 84) std::memcpy(&n, bytes.data() + 80, 4);
    return n;
}

const std::vector<float> special_floats = {std::numeric_limits<float>::quiet_NaN(),
                                           std::numeric_limits<float>::infinity(),
                                           -std::numeric_limits<float>::infinity(),
                                           std::numeric_limits<float>::max(),
                                           std::numeric_limits<float>::denorm_min(),
                                           -0.0f, 0.0f, 1e30f, 0.5f};

// Counts that lie (or, after a cut, tell the truth about a shorter file).
void edit_count(Mutator& m, std::string& bytes) {
    const std::uint32_t n = facet_count(bytes);
    switch (m.below(5)) {
        case 0: put<std::uint32_t>(bytes, 80, n + 1); break;
        case 1: put<std::uint32_t>(bytes, 80, n - 1); break;
        case 2: put<std::uint32_t>(bytes, 80, m.chance(0.5) ? 0u : 0xFFFFFFFFu); break;
        case 3: put<std::uint32_t>(bytes, 80, std::uint32_t(m.below(1u << 31))); break;
        default: {
            const std::uint32_t k = std::uint32_t(m.below(n + 1));
            bytes.resize(std::min<std::size_t>(bytes.size(), 84 + 50 * std::size_t(k)));
            put<std::uint32_t>(bytes, 80, k);
        }
    }
}

void edit_binary(Mutator& m, std::string& bytes) {
    const std::size_t facets = bytes.size() > 84 ? (bytes.size() - 84) / 50 : 0;
    switch (m.below(6)) {
        case 0: case 1: put(bytes, 84 + 50 * m.below(facets) + 4 * m.below(12), m.pick(special_floats)); break;
        case 2: edit_count(m, bytes); break;
        case 3: std::memcpy(bytes.data(), "solid ", std::min<std::size_t>(6, bytes.size())); break;
        case 4: bytes.resize(m.chance(0.5) ? m.below(bytes.size() + 1) : bytes.size() + m.below(100)); break;
        default: m.edit(bytes, {}); break;
    }
}

const std::vector<std::string> ascii_tokens = {
    "facet ", "normal ", "vertex ", "endfacet\n", "outer loop\n", "endloop\n", "solid ", "endsolid", "nan", "inf",
    "1e999", "-1e-999", "0x10", "1e38", " ", "\n", "-", "vertex 0 0 0\n", "vertex nan 0 0\n"};

bool is_binary(const std::string& bytes) { return bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t(facet_count(bytes)); }

CadOptions random_cad_options(Mutator& m) {
    CadOptions o;
    o.scale = m.chance(0.5) ? 0.001 : 1.0;
    const std::vector<double> welds = {0, 1e-9, 1e-6, 1e-3};
    o.weld_tolerance = m.pick(welds);
    return o;
}

}  // namespace

std::string ascii_cube() {
    std::string s = "solid cube\n";
    for (const Facet& f : cube_facets()) {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for (const Corner& c : f)
            s += "      vertex " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + "\n";
        s += "    endloop\n  endfacet\n";
    }
    return s + "endsolid cube\n";
}

std::string binary_cube() {
    const auto facets = cube_facets();
    std::string bytes(84 + 50 * facets.size(), '\0');
    put<std::uint32_t>(bytes, 80, std::uint32_t(facets.size()));
    for (std::size_t t = 0; t < facets.size(); ++t)
        for (std::size_t k = 0; k < 3; ++k)
            for (std::size_t a = 0; a < 3; ++a) put(bytes, 84 + 50 * t + 12 + 12 * k + 4 * a, facets[t][k][a]);
    return bytes;
}

Verdict fuzz_stl_reader(const std::vector<std::string>& corpus, const std::filesystem::path& scratch,
                        std::uint64_t seed) {
    Mutator m(seed);
    std::string bytes = m.pick(corpus);
    const bool binary = is_binary(bytes);
    for (std::size_t n = 1 + m.below(3); n-- > 0;)
        binary ? edit_binary(m, bytes) : m.edit(bytes, ascii_tokens);
    std::ofstream(scratch, std::ios::binary | std::ios::trunc) << bytes;
    const CadOptions options = random_cad_options(m);
    const bool through_cad = m.chance(0.5);
    return {bytes, contract_violation(
                       [&] {
                           if (through_cad) read_cad(scratch, options);
                           else read_stl(scratch);
                       },
                       {scratch.string()})};
}

}  // namespace sphcast::fuzz
