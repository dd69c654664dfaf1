#pragma once
// Bit-for-bit comparison of two runs' particles over every kept field (FieldSpec::kept: the
// state, half-step and property fields a checkpoint holds), group by group, for the
// determinism and restart tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "sphcast/core/particles.hpp"

namespace sphcast::test {

// How the particles of the two groups are paired: index by index (the same order), or by id
// (the cell sort may order them differently).
enum class Pairing { by_index, by_id };

// The names of a group's kept fields, in declaration order.
inline std::vector<std::string> kept_field_names(const ParticleGroup& g) {
    std::vector<std::string> names;
    for (const FieldSpec& f : g.fields())
        if (f.kept()) names.push_back(f.name);
    return names;
}

inline std::string element_text(const Column& c, FieldType type, std::size_t i) {
    std::ostringstream s;
    s.precision(9);
    if (type == FieldType::f32) s << c.as<float>()[i];
    else if (type == FieldType::u32) s << c.as<std::uint32_t>()[i];
    else s << int(c.as<std::uint8_t>()[i]);
    return s.str();
}

// Whether a and b declare the same fields, hold the same particles and agree in every
// component of every kept field bit for bit; a failure names each differing field with its
// first differing particle.
inline testing::AssertionResult kept_fields_identical(const ParticleGroup& a, const ParticleGroup& b, Pairing pairing) {
    if (a.fields() != b.fields()) return testing::AssertionFailure() << "group '" << a.name() << "' declares other fields";
    if (a.size() != b.size())
        return testing::AssertionFailure() << "group '" << a.name() << "' has " << a.size() << " and " << b.size() << " particles";
    std::vector<std::size_t> in_b(a.size());
    std::iota(in_b.begin(), in_b.end(), std::size_t{0});
    const std::uint32_t* id_a = integer_field<std::uint32_t>(a, "id");
    if (pairing == Pairing::by_id) {
        const std::uint32_t* id_b = integer_field<std::uint32_t>(b, "id");
        std::unordered_map<std::uint32_t, std::size_t> at;
        for (std::size_t j = 0; j < b.size(); ++j) at[id_b[j]] = j;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const auto it = at.find(id_a[i]);
            if (it == at.end()) return testing::AssertionFailure() << "id " << id_a[i] << " of group '" << a.name() << "' is missing";
            in_b[i] = it->second;
        }
    }
    std::ostringstream diffs;
    for (FieldId f = 0; f < a.fields().size(); ++f) {
        const FieldSpec& spec = a.spec(f);
        if (!spec.kept()) continue;
        for (int k = 0; k < spec.components; ++k) {
            const Column &ca = a.column(f, k), &cb = b.column(f, k);
            std::size_t differing = 0, first = 0;
            for (std::size_t i = 0; i < a.size(); ++i)
                if (std::memcmp(ca.at(i), cb.at(in_b[i]), ca.element_bytes()) != 0 && differing++ == 0) first = i;
            if (differing > 0)
                diffs << "\n  " << a.name() << "." << spec.name << "[" << k << "]: " << differing << " particles differ, first id "
                      << id_a[first] << ": " << element_text(ca, spec.type, first) << " against "
                      << element_text(cb, spec.type, in_b[first]);
        }
    }
    if (!diffs.str().empty()) return testing::AssertionFailure() << "kept fields differ:" << diffs.str();
    return testing::AssertionSuccess();
}

// The same for every group of a run, and the next id.
template <int D>
void expect_kept_fields_identical(const Particles<D>& a, const Particles<D>& b, Pairing pairing) {
    EXPECT_TRUE(kept_fields_identical(a.fluid, b.fluid, pairing));
    EXPECT_TRUE(kept_fields_identical(a.inlet, b.inlet, pairing));
    EXPECT_TRUE(kept_fields_identical(a.wall, b.wall, pairing));
    EXPECT_EQ(a.next_id, b.next_id);
}

}  // namespace sphcast::test
