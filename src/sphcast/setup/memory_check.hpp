#pragma once
// Refuses a die that would not fit in memory before anything large is allocated: the
// particle count follows from the cavity's measure and its wall surface at the chosen dp.
#include <cstddef>
#include <string>

namespace sphcast {

// Bytes a run needs per particle, fields, cell grid and scratch together, with headroom
// (a run measures 90-250 bytes; see summary.json bytes_per_particle).
inline constexpr double bytes_per_particle_budget = 300;

struct ParticleEstimate {
    double fluid = 0;  // when the cavity is full
    double wall = 0;
    double bytes() const { return (fluid + wall) * bytes_per_particle_budget; }
};

// measure: cavity area (2D) or volume (3D); boundary: perimeter (2D) or surface area (3D).
ParticleEstimate estimate_particles(int dimension, double measure, double boundary, double dp, int wall_rows);

// MemAvailable of /proc/meminfo in bytes; 0 where unknown.
std::size_t available_memory_bytes();

// Throws InputError naming the file, the estimate, the memory there is and a spacing that
// would fit, when the estimate exceeds the available memory.
void check_fits_in_memory(const ParticleEstimate& e, double dp, int dimension, const std::string& file);

}  // namespace sphcast
