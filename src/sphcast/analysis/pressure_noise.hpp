#pragma once
// Figures of the paper's Fig. 5 comparison (pressure oscillation with and without artificial
// viscosity and MLS): how far each particle's pressure strays from its neighbours' kernel
// average, and how many particles splashed away from the bulk.
#include <cmath>

#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/core/particle_group.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {

// RMS over fluid particles of p_i minus the Shepard average of the other fluid particles'
// pressures, sum_j p_j V_j W_ij / sum_j V_j W_ij. A smooth field gives ~0, particle-scale
// oscillation gives about its amplitude. `grid` must be built on `fluid`.
template <int D>
double pressure_noise_rms(const ParticleGroup& fluid, const CellGrid<D>& grid, const CubicSplineKernel<D>& kernel) {
    const VectorRef<D> x = vector_field<D>(fluid, "position");
    const float *mass = fluid.scalar_data("mass"), *density = fluid.scalar_data("density"), *pressure = fluid.scalar_data("pressure");
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        double weighted = 0, weight = 0;
        grid.for_each_neighbour(x, x[i], [&](std::size_t j, const Vec<D>&, real r2) {
            if (j == i) return;
            const double w = kernel.value(std::sqrt(r2)) * mass[j] / density[j];
            weighted += w * pressure[j];
            weight += w;
        });
        if (weight <= 0) continue;
        const double d = pressure[i] - weighted / weight;
        sum += d * d;
        ++count;
    }
    return count ? std::sqrt(sum / double(count)) : 0.0;
}

// Fluid particles with no other fluid particle within `reach` (e.g. 1.5 dp): drops that
// left the bulk. `grid` must be built on `fluid` with a support of at least `reach`.
template <int D>
std::size_t splashed_particles(const ParticleGroup& fluid, const CellGrid<D>& grid, double reach) {
    const VectorRef<D> x = vector_field<D>(fluid, "position");
    std::size_t n = 0;
    const double reach2 = reach * reach;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        bool alone = true;
        grid.for_each_neighbour(x, x[i], [&](std::size_t j, const Vec<D>&, real r2) {
            if (j != i && r2 <= reach2) alone = false;
        });
        n += alone;
    }
    return n;
}

}  // namespace sphcast
