#pragma once
// Tait equation of state, Eq. 8: P = B [(rho/rho0)^gamma - 1], B = rho0 c0^2 / gamma.
#include <cmath>
#include <type_traits>

#include "sphcast/core/simd.hpp"

#include "sphcast/core/vec.hpp"

namespace sphcast {

struct TaitEquationOfState {
    real rho0 = 1000;
    real c0 = 10;
    real gamma = 7;
    real B = 0;

    TaitEquationOfState() = default;
    TaitEquationOfState(real rho0_, real c0_, real gamma_ = 7)
        : rho0(rho0_), c0(c0_), gamma(gamma_), B(rho0_ * c0_ * c0_ / gamma_) {}

    // Eq. 8; gamma = 7 is evaluated by multiplications (it runs once per particle per step).
    real tait_pressure(real rho) const {
        const real x = rho / rho0;
        if (gamma == 7) { const real x2 = x * x, x3 = x2 * x; return B * (x3 * x3 * x - 1); }
        return B * (std::pow(x, gamma) - 1);
    }

    // Inverse of Eq. 8, used to set hydrostatic initial densities.
    real density_for_pressure(real p) const { return rho0 * std::pow(1 + p / B, 1 / gamma); }

    // Local sound speed c = c0 (rho/rho0)^((gamma-1)/2), used by the time step, Eq. 14.
    // Per pair in the artificial viscosity, so R may be a SIMD pack; gamma = 7 is the case
    // the passes run (other exponents go through exp and log).
    template <Lane R = real>
    R sound_speed(R rho) const {
        const R x = rho / rho0;
        if (gamma == 7) return c0 * x * x * x;
        if constexpr (std::is_same_v<R, real>) return c0 * std::pow(x, (gamma - 1) / 2);
        else return c0 * stdx::exp(stdx::log(x) * ((gamma - 1) / 2));
    }
};

}  // namespace sphcast
