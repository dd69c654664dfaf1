#pragma once
// Line fits and whole-field diagnostics: the hydrostatic check fits p against depth,
// and every run reports energies, mass and the largest density deviation.
#include <cstddef>
#include <vector>

#include "sphcast/core/vec.hpp"
#include "sphcast/core/particle_group.hpp"

namespace sphcast {

struct LineFit {
    double slope, intercept;
};

// Least-squares line y = slope * x + intercept.
// Throws InputError on mismatched sizes, fewer than 2 points or all x equal.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// The height of a column at rest in a box tank, from its mass: the fluid rows between the side
// walls (on the tank box's faces) fill (extent - dp) of each horizontal axis.
template <int D, class Box>
double column_height(const ParticleGroup& fluid, double rho0, const Box& tank, double dp) {
    double area = 1, volume = 0;
    for (int a = 0; a < D - 1; ++a) area *= tank.max[a] - tank.min[a] - dp;
    const float* mass = fluid.scalar_data("mass");
    for (std::size_t i = 0; i < fluid.size(); ++i) volume += mass[i] / rho0;
    return volume / area;
}

template <int D>
struct FieldStats {
    double max_speed;
    double max_density_deviation;  // max |rho/rho0 - 1| over fluid
    double kinetic_energy;         // sum 0.5 m |v|^2
    double potential_energy;       // sum -m g.x, zero at the origin
    double total_mass;
    std::size_t fluid_count;
};

// Sums over fluid particles only, using the predicted fields `velocity` and `density`
// at t. One serial loop in index order, so the result does not depend on the thread
// count (it does depend on the particle order, which the cell sort changes).
// All zero for a set without fluid. Throws InputError if rho0 <= 0.
template <int D>
FieldStats<D> field_stats(const ParticleGroup& fluid, double rho0, const Vec<D, double>& gravity);

}  // namespace sphcast
