#pragma once
// Line fits and whole-field diagnostics: the hydrostatic check fits p against depth,
// and every run reports energies, mass and the largest density deviation.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sphcast/core/exact_sum.hpp"
#include "sphcast/core/vec.hpp"
#include "sphcast/core/particle_group.hpp"

namespace sphcast {

struct LineFit {
    double slope, intercept;
};

// Least-squares line y = slope * x + intercept, its sums exact: the same line for the points
// in any order.
// Throws InputError on mismatched sizes, fewer than 2 points or all x equal.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// The fluid's volume at its rest density, the sum of m / rho0, exactly (in any order).
inline ExactSum rest_volume(const ParticleGroup& fluid, double rho0) {
    ExactSum volume;
    const float* mass = fluid.scalar_data("mass");
    for (std::size_t i = 0; i < fluid.size(); ++i) volume.add(mass[i] / rho0);
    return volume;
}

// The height of a column at rest in a box tank, from its volume: the fluid rows between the
// side walls (on the tank box's faces) fill (extent - dp) of each horizontal axis.
template <int D, class Box>
double column_height(double volume, const Box& tank, double dp) {
    double area = 1;
    for (int a = 0; a < D - 1; ++a) area *= tank.max[a] - tank.min[a] - dp;
    return volume / area;
}
template <int D, class Box>
double column_height(const ParticleGroup& fluid, double rho0, const Box& tank, double dp) {
    return column_height<D>(rest_volume(fluid, rho0).value(), tank, dp);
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

// FieldStats in parts that add up over processes: the sums are exact, so a distributed run's
// pieces, added as integers, give one process's figures bit for bit, in any order.
struct FieldSums {
    ExactSum kinetic_energy, potential_energy, total_mass;
    std::int64_t fluid_count = 0;
    double max_speed2 = 0, max_density_deviation = 0;

    // The sums and the count as integers (they add element by element) and the two maxima.
    static constexpr int integers = 3 * ExactSum::integers + 1;
    std::vector<std::int64_t> sums() const;
    std::array<double, 2> maxima() const { return {max_speed2, max_density_deviation}; }
    static FieldSums from(std::span<const std::int64_t> sums, std::array<double, 2> maxima);

    template <int D>
    FieldStats<D> stats() const {
        return {std::sqrt(max_speed2), max_density_deviation, kinetic_energy.value(), potential_energy.value(),
                total_mass.value(), std::size_t(fluid_count)};
    }
};

// Sums over the fluid particles of a group (not its ghost copies of other processes'), using
// the predicted fields `velocity` and `density` at t. The sums are exact, so neither the
// thread count nor the particle order changes them. All zero for a set without fluid. Throws
// InputError if rho0 <= 0.
template <int D>
FieldSums field_sums(const ParticleGroup& fluid, double rho0, const Vec<D, double>& gravity);
template <int D>
FieldStats<D> field_stats(const ParticleGroup& fluid, double rho0, const Vec<D, double>& gravity) {
    return field_sums<D>(fluid, rho0, gravity).template stats<D>();
}

}  // namespace sphcast
