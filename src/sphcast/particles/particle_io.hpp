#pragma once
// Every ParticleSet field in a checkpoint, in its current (cell-sorted) order, so a resumed
// run sees exactly the arrays the uninterrupted one would.
#include "sphcast/output/binary_stream.hpp"
#include "sphcast/particles/particle_set.hpp"

namespace sphcast {

template <int D>
void save_particles(BinaryWriter& out, const ParticleSet<D>& p) {
    out.pod(p.next_id);
    p.for_each_field([&](auto& field) { out.vec(field); });
}

// Throws InputError (through the reader) if the fields are cut short or of unequal length.
template <int D>
ParticleSet<D> load_particles(BinaryReader& in) {
    ParticleSet<D> p;
    p.next_id = in.pod<std::uint32_t>();
    p.for_each_field([&](auto& field) { field = in.template vec<typename std::decay_t<decltype(field)>::value_type>(); });
    p.for_each_field([&](auto& field) {
        if (field.size() != p.size()) in.fail("particle fields of unequal length");
    });
    return p;
}

}  // namespace sphcast
