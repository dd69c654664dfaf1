#pragma once
// The two gather passes of a step. Each particle sums over its own neighbours and writes only
// its own fields, so the result is the same for any number of threads.
//   pass 1: density rate (Eq. 5) and shear strain rate (for Eq. 6);
//   pass 2: accelerations (Eqs. 6, 7, 9 and body force), XSPH (Eq. 21) and the time-step limits (Eq. 14).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sphcast/integrate/time_step.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/particles/particle_set.hpp"
#include "sphcast/physics/artificial_viscosity.hpp"
#include "sphcast/physics/continuity.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/kernel.hpp"
#include "sphcast/physics/lennard_jones.hpp"
#include "sphcast/physics/momentum.hpp"
#include "sphcast/physics/strain_rate.hpp"
#include "sphcast/physics/xsph.hpp"

namespace sphcast {

template <int D>
struct PhysicsModel {
    CubicSplineKernel<D> kernel;
    TaitEquationOfState eos;
    real viscosity = 0;  // dynamic mu
    bool artificial_viscosity = true;
    real av_alpha = 0;
    real av_beta = 0;
    real xsph_epsilon = 0;
    bool no_slip = true;
    bool wall_pressure = true;  // walls push with their extrapolated pressure (physics/wall_pressure.hpp)
    LennardJonesWall lj;
    Vec<D> gravity{};

    // Walls, and the inlet boundary particles, enter the viscous term only for no-slip walls.
    bool shears_with(Kind k) const { return no_slip || is_inlet(k); }
    // Particles that repel the fluid with Eq. 9.
    static bool repels(Kind k) { return k == Kind::wall || k == Kind::inlet_control; }
};

// Smallest time-step limits seen in pass 2 (Eq. 14), before the safety factors of Eq. 15.
struct StepLimits {
    double courant = std::numeric_limits<double>::infinity();
    double force = std::numeric_limits<double>::infinity();
};

// Pass 1 for one particle.
template <int D>
void density_and_strain_rate(ParticleSet<D>& p, const CellGrid<D>& grid, const PhysicsModel<D>& m, std::size_t i) {
    const bool fluid_i = is_fluid(p.kind[i]);
    real drho = 0, divergence = 0;
    SymTensor<D> eps{};
    const Vec<D> vi = p.velocity[i];
    grid.for_each_neighbour(p, i, [&](std::size_t j, const Vec<D>& x_ij, real r2) {
        if (j == i) return;
        const Kind kj = p.kind[j];
        const Vec<D> grad_w = m.kernel.gradient(x_ij, std::sqrt(r2));
        const Vec<D> v_ji = p.velocity[j] - vi;
        if (fluid_i && takes_part_in_density(kj)) drho += continuity_density_rate(p.mass[j], -v_ji, grad_w);  // Eq. 5
        // Walls that push with pressure also compress the fluid approaching them. They are at
        // rest: their `velocity` field holds the no-slip extrapolation, used for shear only.
        if (fluid_i && is_wall(kj) && m.wall_pressure) drho += continuity_density_rate(p.mass[j], vi, grad_w);
        if (is_fluid(kj) || m.shears_with(kj))
            strain_rate_accumulate(eps, divergence, p.mass[j] / p.density[j], v_ji, grad_w);
    });
    strain_rate_finish(eps, divergence);
    p.strain_rate[i] = eps;
    p.density_rate[i] = drho;
}

// Walls need a strain rate only where they exert viscous stress on fluid within reach:
// wall_sees_fluid (from no_slip_wall_velocities, one flag per particle) says which walls have
// fluid within their support; without it the cells around a wall are asked.
template <int D>
void density_and_strain_rates(ParticleSet<D>& p, const CellGrid<D>& grid, const PhysicsModel<D>& m,
                              const std::vector<char>* wall_sees_fluid = nullptr) {
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Kind k = p.kind[i];
        const bool needed = is_fluid(k) ||
            (m.shears_with(k) && (is_wall(k) && wall_sees_fluid ? (*wall_sees_fluid)[i] != 0 : grid.fluid_near(p, std::size_t(i))));
        if (needed) density_and_strain_rate(p, grid, m, std::size_t(i));
    }
}

// Pass 2 for one fluid particle; returns its time-step limits.
template <int D>
StepLimits acceleration_of(ParticleSet<D>& p, const CellGrid<D>& grid, const PhysicsModel<D>& m, std::size_t i) {
    const real h = m.kernel.h;
    const real rho_i = p.density[i];
    const real p_i = p.pressure[i] / (rho_i * rho_i);
    const real mu_i = m.viscosity / (rho_i * rho_i);
    const real c_i = m.eos.sound_speed(rho_i);
    const Vec<D> vi = p.velocity[i];
    const SymTensor<D> eps_i = p.strain_rate[i];
    Vec<D> acc = m.gravity, xsph{};
    real max_phi = 0;
    grid.for_each_neighbour(p, i, [&](std::size_t j, const Vec<D>& x_ij, real r2) {
        if (j == i) return;
        const Kind kj = p.kind[j];
        if (PhysicsModel<D>::repels(kj)) acc += lennard_jones_wall_force(m.lj, x_ij, r2);  // Eq. 9
        const bool fluid_j = takes_part_in_density(kj);
        const bool shear = fluid_j || m.shears_with(kj);
        const bool wall_push = is_wall(kj) && m.wall_pressure;
        if (!shear && !wall_push) return;
        const real r = std::sqrt(r2);
        const Vec<D> grad_w = m.kernel.gradient(x_ij, r);
        const real rho_j = p.density[j];
        if (shear) acc += viscous_acceleration(p.mass[j], mu_i, eps_i, m.viscosity / (rho_j * rho_j), p.strain_rate[j], grad_w);  // Eq. 6
        if (wall_push) acc += pressure_acceleration(p.mass[j], p_i, p.pressure[j] / (rho_j * rho_j), real(0), grad_w);  // Eq. 6
        if (!fluid_j) return;
        const Vec<D> v_ij = vi - p.velocity[j];
        const real phi = approach_rate(h, v_ij, x_ij, r2);
        max_phi = std::max(max_phi, -phi);
        const real rho_mean = real(0.5) * (rho_i + rho_j);
        const real pi_ij = m.artificial_viscosity
            ? monaghan_artificial_viscosity(phi, real(0.5) * (c_i + m.eos.sound_speed(rho_j)), rho_mean, m.av_alpha, m.av_beta)
            : real(0);  // Eq. 7
        acc += pressure_acceleration(p.mass[j], p_i, p.pressure[j] / (rho_j * rho_j), pi_ij, grad_w);  // Eq. 6
        if (m.xsph_epsilon > 0)
            xsph += xsph_correction(m.xsph_epsilon, p.mass[j], rho_mean, -v_ij, m.kernel.value(r));  // Eq. 21
    });
    p.acceleration[i] = acc;
    p.xsph_velocity[i] = xsph;
    const double alpha = m.artificial_viscosity ? m.av_alpha : 0, beta = m.artificial_viscosity ? m.av_beta : 0;
    return {courant_time_step(h, c_i, alpha, beta, max_phi), force_time_step(h, norm(acc))};
}

template <int D>
StepLimits accelerations(ParticleSet<D>& p, const CellGrid<D>& grid, const PhysicsModel<D>& m) {
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
    double courant = std::numeric_limits<double>::infinity(), force = courant;
#pragma omp parallel for schedule(dynamic, 256) reduction(min : courant, force)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (!is_fluid(p.kind[i])) continue;
        const StepLimits l = acceleration_of(p, grid, m, std::size_t(i));
        courant = std::min(courant, l.courant);
        force = std::min(force, l.force);
    }
    return {courant, force};
}

}  // namespace sphcast
