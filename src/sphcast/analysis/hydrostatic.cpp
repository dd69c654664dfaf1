#include "sphcast/analysis/hydrostatic.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sphcast/core/error.hpp"

namespace sphcast {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size())
        throw InputError("fit_line: " + std::to_string(x.size()) + " x values but " +
                         std::to_string(y.size()) + " y values");
    const std::size_t n = x.size();
    if (n < 2) throw InputError("fit_line: needs at least 2 points, got " + std::to_string(n));

    // Centred sums: the uncentred normal equations lose digits when x is far from 0.
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) { mx += x[i]; my += y[i]; }
    mx /= n;
    my /= n;
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    if (!(sxx > 0)) throw InputError("fit_line: all x values are equal, the slope is undefined");
    const double slope = sxy / sxx;
    return {slope, my - slope * mx};
}

template <int D>
FieldStats<D> field_stats(const ParticleGroup& fluid, double rho0, const Vec<D, double>& gravity) {
    if (!(rho0 > 0)) throw InputError("field_stats: rest density must be positive");
    FieldStats<D> s{0, 0, 0, 0, 0, 0};
    double max_speed2 = 0;
    const float* mass = fluid.scalar_data("mass");
    const float* density = fluid.scalar_data("density");
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const Vec<D> x = vector_at<D>(fluid, "position", i), v = vector_at<D>(fluid, "velocity", i);
        const double m = mass[i];
        double v2 = 0, gx = 0;
        for (int a = 0; a < D; ++a) {
            v2 += double(v[a]) * v[a];
            gx += gravity[a] * x[a];
        }
        max_speed2 = std::max(max_speed2, v2);
        s.max_density_deviation = std::max(s.max_density_deviation, std::abs(density[i] / rho0 - 1));
        s.kinetic_energy += 0.5 * m * v2;
        s.potential_energy -= m * gx;
        s.total_mass += m;
        ++s.fluid_count;
    }
    s.max_speed = std::sqrt(max_speed2);
    return s;
}

template FieldStats<2> field_stats<2>(const ParticleGroup&, double, const Vec<2, double>&);
template FieldStats<3> field_stats<3>(const ParticleGroup&, double, const Vec<3, double>&);

}  // namespace sphcast
