#include "sphcast/analysis/poiseuille.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/core/exact_sum.hpp"

namespace sphcast {
namespace {

void check_channel(double gap, double nu) {
    if (!(gap > 0)) throw InputError("Poiseuille reference: the gap must be positive");
    if (!(nu > 0)) throw InputError("Poiseuille reference: the viscosity must be positive");
}

}  // namespace

double poiseuille_peak(double gap, double nu, double g) {
    check_channel(gap, nu);
    return g * gap * gap / (8 * nu);
}

double poiseuille_velocity(double y, double t, double gap, double nu, double g, int terms) {
    check_channel(gap, nu);
    if (terms < 1) throw InputError("Poiseuille reference: needs at least one series term");
    const double steady = g / (2 * nu) * y * (gap - y);
    if (t < 0 || std::isinf(t)) return steady;

    constexpr double pi = std::numbers::pi;
    const double amplitude = 4 * g * gap * gap / (nu * pi * pi * pi);
    const double decay = pi * pi * nu * t / (gap * gap);
    double transient = 0;
    for (int n = 0; n < terms; ++n) {
        const double k = 2 * n + 1;
        transient += amplitude / (k * k * k) * std::sin(k * pi * y / gap) * std::exp(-k * k * decay);
    }
    return steady - transient;
}

double profile_l2_error(const std::vector<double>& y, const std::vector<double>& u, double t,
                        double gap, double nu, double g) {
    if (y.size() != u.size())
        throw InputError("profile_l2_error: " + std::to_string(y.size()) + " positions but " +
                         std::to_string(u.size()) + " velocities");
    if (y.empty()) throw InputError("profile_l2_error: empty profile");
    ExactSum sum2;  // in any order the same: a distributed run's profile arrives in process order
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double e = u[i] - poiseuille_velocity(y[i], t, gap, nu, g);
        sum2.add(e * e);
    }
    return std::sqrt(sum2.value() / double(y.size())) / poiseuille_peak(gap, nu, g);
}

}  // namespace sphcast
