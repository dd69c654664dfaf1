#pragma once
// The particles of a run, in three groups that the passes treat differently: the melt
// (integrated in time), the inlet set (moved by the inlet, Sec. 4.1.2) and the die's walls
// (at rest, sorted into cells once). Each group declares its own fields (core/particle_group.hpp),
// so walls carry no half-step state and the melt no wall normals.
#include <cstdint>

#include "sphcast/core/particle_group.hpp"

namespace sphcast {

// The kinds of particle, as the VTU snapshots write them (field "kind": the group, and for the
// inlet set its "control_row" field).
enum class Kind : std::uint8_t {
    fluid = 0,          // moves with the flow
    wall = 1,           // fixed Lennard-Jones wall particle, Eq. 9
    inlet_virtual = 2,  // moves at the inlet velocity, takes part in SPH sums (Sec. 4.1.2)
    inlet_control = 3,  // inlet particles that push the fluid with Eq. 9 (Sec. 4.1.2)
};

template <int D>
struct Particles {
    ParticleGroup fluid{"fluid"};
    ParticleGroup inlet{"inlet"};
    ParticleGroup wall{"wall"};
    std::uint32_t next_id = 0;  // ids are unique over all groups and never reused

    template <class F> void for_each_group(F&& f) { f(fluid); f(inlet); f(wall); }
    template <class F> void for_each_group(F&& f) const { f(fluid); f(inlet); f(wall); }

    std::size_t size() const { return fluid.size() + inlet.size() + wall.size(); }
    std::size_t bytes() const { return fluid.bytes() + inlet.bytes() + wall.bytes(); }
};

}  // namespace sphcast
