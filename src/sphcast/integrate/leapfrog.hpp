#pragma once
// Leapfrog time integration, Eqs. 10-12, with a variable time step: the state kept between
// steps is position at t and velocity and density at t - dt/2.
#include <cstddef>

#include "sphcast/particles/particle_set.hpp"

namespace sphcast {

// Eq. 11: predicts density and velocity at t from the half-step state and the previous rates.
// Before the first step (dt_prev = 0) the state at t0 is the initial state itself.
template <int D>
void leapfrog_predict(ParticleSet<D>& p, double dt_prev) {
    const real half = real(0.5 * dt_prev);
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (!is_fluid(p.kind[i])) continue;
        p.density[i] = p.density_half[i] + half * p.density_rate[i];
        p.velocity[i] = p.velocity_half[i] + p.acceleration[i] * half;
    }
}

// Eq. 10 (first step, from the initial state, which the half-step fields hold at t0) and
// Eq. 12 (later steps): advances density and velocity over the mid-points
// t - dt_prev/2 -> t + dt/2 and moves particles with the XSPH velocity, Eq. 21.
template <int D>
void leapfrog_advance(ParticleSet<D>& p, double dt_prev, double dt) {
    const real kick = real(dt_prev > 0 ? 0.5 * (dt_prev + dt) : 0.5 * dt);
    const real drift = real(dt);
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (!is_fluid(p.kind[i])) continue;
        p.density_half[i] += kick * p.density_rate[i];
        p.velocity_half[i] += p.acceleration[i] * kick;
        p.position[i] += (p.velocity_half[i] + p.xsph_velocity[i]) * drift;
    }
}

}  // namespace sphcast
