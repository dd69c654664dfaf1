#pragma once
// Variable time step, Eqs. 14-15, plus the viscous diffusion limit for low-Reynolds flows.
#include <algorithm>
#include <cmath>
#include <limits>

namespace sphcast {

// Per-particle Courant-viscous limit, Eq. 14: h / (c_i + 0.6 (alpha c_i + beta max_j phi_ij)).
inline double courant_time_step(double h, double c_i, double alpha, double beta, double max_phi) {
    return h / (c_i + 0.6 * (alpha * c_i + beta * max_phi));
}

// Per-particle force limit, Eq. 14: sqrt(h / |f_i|).
inline double force_time_step(double h, double f_i) {
    return f_i > 0 ? std::sqrt(h / f_i) : std::numeric_limits<double>::infinity();
}

// Explicit viscous diffusion limit h^2 / nu (times a safety factor, applied by the caller).
inline double viscous_time_step(double h, double nu) {
    return nu > 0 ? h * h / nu : std::numeric_limits<double>::infinity();
}

struct TimeStepFactors {
    double cfl = 0.4;       // lambda1
    double force = 0.25;    // lambda2
    double viscous = 0.125;
    double max_dt = 1.0;
};

// Eq. 15 with the minimum of the limits, each with its safety factor.
inline double combined_time_step(const TimeStepFactors& k, double dt_cv, double dt_f, double dt_nu) {
    return std::min({k.cfl * dt_cv, k.force * dt_f, k.viscous * dt_nu, k.max_dt});
}

}  // namespace sphcast
