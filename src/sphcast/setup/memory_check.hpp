#pragma once
// Refuses a case that would not fit in memory before anything large is allocated: the
// particle count follows from the cavity's measure and its wall surface at the chosen dp (a
// die), or from the boxes' lattices (a box case), and the bytes per particle from the fields
// the scheme declares.
#include <cstddef>
#include <string>

#include "sphcast/core/particles.hpp"

namespace sphcast {

// Bytes a run holds per particle of each group: its declared fields, the neighbour search
// and the per-step scratch (the cell sort's order and copy, the MLS buffer).
struct ParticleBytes {
    double fluid = 150;
    double wall = 100;
};

template <int D>
ParticleBytes bytes_per_particle(const Particles<D>& declared) {
    auto fields = [](const ParticleGroup& g) {
        double b = 0;
        for (const FieldSpec& f : g.fields()) b += double(f.components) * (f.type == FieldType::u8 ? 1 : 4);
        return b;
    };
    // Both: the cell sort's order, cell index and one column's copy (12 B; the walls are
    // sorted once, but while the fluid is already there) and the cell starts (about 1 B).
    // Fluid: the MLS buffer (4 B).
    return {fields(declared.fluid) + 17, fields(declared.wall) + 13};
}

struct ParticleEstimate {
    double fluid = 0;  // when the cavity is full
    double wall = 0;
    ParticleBytes per;
    double bytes() const { return fluid * per.fluid + wall * per.wall; }
};

// measure: cavity area (2D) or volume (3D); boundary: perimeter (2D) or surface area (3D).
ParticleEstimate estimate_particles(int dimension, double measure, double boundary, double dp, int wall_rows,
                                    ParticleBytes per = {});

// MemAvailable of /proc/meminfo in bytes; 0 where unknown.
std::size_t available_memory_bytes();

// Throws InputError naming the file, the estimate, the memory there is and a spacing that
// would fit, when the estimate exceeds the available memory. `what` names the thing
// measured ("the die", "the case").
void check_fits_in_memory(const ParticleEstimate& e, double dp, int dimension, const std::string& file,
                          const std::string& what = "the die");

}  // namespace sphcast
