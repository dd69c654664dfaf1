#pragma once
// Adding particles to a run's groups at set-up: each new particle gets the next id and the
// fields a set-up knows (position, velocity, mass, density, wall geometry); every other field
// starts at zero. Not for the step loop: each call looks its fields up by name.
#include "sphcast/core/particles.hpp"

namespace sphcast {

// A melt particle at x with velocity v, mass m and density rho (its half-step state too).
template <int D>
std::size_t add_fluid_particle(Particles<D>& p, const Vec<D>& x, const Vec<D>& v, real m, real rho) {
    ParticleGroup& g = p.fluid;
    const std::size_t k = g.append();
    vector_field<D>(g, "position").set(k, x);
    vector_field<D>(g, "velocity").set(k, v);
    vector_field<D>(g, "velocity_half").set(k, v);
    g.scalar("density")[k] = rho;
    g.scalar("density_half")[k] = rho;
    g.scalar("mass")[k] = m;
    integer_field<std::uint32_t>(g, "id")[k] = p.next_id++;
    return k;
}

// A wall particle at x, of mass m at rest density rho, with the unit normal of the wall
// surface into the fluid and its depth behind that surface (0 on it).
template <int D>
std::size_t add_wall_particle(Particles<D>& p, const Vec<D>& x, real m, real rho, const Vec<D>& normal, real depth) {
    ParticleGroup& g = p.wall;
    const std::size_t k = g.append();
    vector_field<D>(g, "position").set(k, x);
    vector_field<D>(g, "wall_normal").set(k, normal);
    g.scalar("wall_depth")[k] = depth;
    g.scalar("density")[k] = rho;
    g.scalar("mass")[k] = m;
    integer_field<std::uint32_t>(g, "id")[k] = p.next_id++;
    return k;
}

}  // namespace sphcast
