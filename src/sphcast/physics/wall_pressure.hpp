#pragma once
// Wall pressure extrapolated from the fluid (Adami, Hu & Adams 2012), so that the pressure
// term of Eq. 6 has a full kernel at walls and the fluid is not pulled into them:
//   p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
// never below zero, with the wall density from the inverse of Eq. 8. Eq. 9 still stops
// any particle that gets too close. The paper's walls are repulsive only (walls.pressure: false).
// The inlet particles get their pressure the same way: they are the melt behind the gate, and
// the spawned rows inherit it (Sec. 4.1.2); the shot's own acceleration is left out of it.
#include <algorithm>
#include <cmath>

#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/particles/particle_set.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {

template <int D>
real extrapolated_wall_pressure(const ParticleSet<D>& p, const CellGrid<D>& grid, const CubicSplineKernel<D>& kernel,
                                const Vec<D>& gravity, std::size_t w) {
    real sum = 0, weight = 0;
    grid.for_each_fluid_neighbour(p, w, [&](std::size_t f, const Vec<D>& x_wf, real r2) {
        const real wgt = kernel.value(std::sqrt(r2));
        sum += wgt * (p.pressure[f] + p.density[f] * dot(gravity, x_wf));
        weight += wgt;
    });
    return weight > 0 ? std::max(real(0), sum / weight) : real(0);
}

template <int D>
void wall_pressures(ParticleSet<D>& p, const CellGrid<D>& grid, const CubicSplineKernel<D>& kernel,
                    const TaitEquationOfState& eos, const Vec<D>& gravity) {
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (!is_wall(p.kind[i]) && !is_inlet(p.kind[i])) continue;
        p.pressure[i] = grid.fluid_near(p, std::size_t(i)) ? extrapolated_wall_pressure(p, grid, kernel, gravity, std::size_t(i)) : 0;
        p.density[i] = eos.density_for_pressure(p.pressure[i]);
    }
}

// Eq. 8 for every fluid particle.
template <int D>
void tait_pressures(ParticleSet<D>& p, const TaitEquationOfState& eos) {
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        if (is_fluid(p.kind[i])) p.pressure[i] = eos.tait_pressure(p.density[i]);
}

}  // namespace sphcast
