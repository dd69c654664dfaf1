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
    ExactSum sx, sy;
    for (std::size_t i = 0; i < n; ++i) { sx.add(x[i]); sy.add(y[i]); }
    const double mx = sx.value() / double(n), my = sy.value() / double(n);
    ExactSum centred_xx, centred_xy;
    for (std::size_t i = 0; i < n; ++i) {
        centred_xx.add((x[i] - mx) * (x[i] - mx));
        centred_xy.add((x[i] - mx) * (y[i] - my));
    }
    const double sxx = centred_xx.value(), sxy = centred_xy.value();
    if (!(sxx > 0)) throw InputError("fit_line: all x values are equal, the slope is undefined");
    const double slope = sxy / sxx;
    return {slope, my - slope * mx};
}

template <int D>
FieldSums field_sums(const ParticleGroup& fluid, double rho0, const Vec<D, double>& gravity) {
    if (!(rho0 > 0)) throw InputError("field_stats: rest density must be positive");
    FieldSums s;
    const float* mass = fluid.scalar_data("mass");
    const float* density = fluid.scalar_data("density");
    const std::uint8_t* ghost = halo_markers(fluid);
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        if (ghost && ghost[i]) continue;
        const Vec<D> x = vector_at<D>(fluid, "position", i), v = vector_at<D>(fluid, "velocity", i);
        const double m = mass[i];
        double v2 = 0, gx = 0;
        for (int a = 0; a < D; ++a) {
            v2 += double(v[a]) * v[a];
            gx += gravity[a] * x[a];
        }
        s.max_speed2 = std::max(s.max_speed2, v2);
        s.max_density_deviation = std::max(s.max_density_deviation, std::abs(density[i] / rho0 - 1));
        s.kinetic_energy.add(0.5 * m * v2);
        s.potential_energy.add(-m * gx);
        s.total_mass.add(m);
        ++s.fluid_count;
    }
    return s;
}

std::vector<std::int64_t> FieldSums::sums() const {
    std::vector<std::int64_t> out(integers);
    const std::span<std::int64_t> all(out);
    kinetic_energy.write(all.subspan(0, ExactSum::integers));
    potential_energy.write(all.subspan(ExactSum::integers, ExactSum::integers));
    total_mass.write(all.subspan(2 * ExactSum::integers, ExactSum::integers));
    out.back() = fluid_count;
    return out;
}

FieldSums FieldSums::from(std::span<const std::int64_t> sums, std::array<double, 2> maxima) {
    if (sums.size() != std::size_t(integers)) throw RunError("FieldSums::from: wrong number of sums");
    FieldSums s;
    s.kinetic_energy = ExactSum::read(sums.subspan(0, ExactSum::integers));
    s.potential_energy = ExactSum::read(sums.subspan(ExactSum::integers, ExactSum::integers));
    s.total_mass = ExactSum::read(sums.subspan(2 * ExactSum::integers, ExactSum::integers));
    s.fluid_count = sums.back();
    s.max_speed2 = maxima[0];
    s.max_density_deviation = maxima[1];
    return s;
}

template FieldSums field_sums<2>(const ParticleGroup&, double, const Vec<2, double>&);
template FieldSums field_sums<3>(const ParticleGroup&, double, const Vec<3, double>&);

}  // namespace sphcast
