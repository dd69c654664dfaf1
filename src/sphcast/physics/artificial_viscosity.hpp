#pragma once
#include "sphcast/core/vec.hpp"

namespace sphcast {

// phi_ij = h v_ij . x_ij / (|x_ij|^2 + (0.1 h)^2), used by Eqs. 7 and 14.
template <int D>
inline real approach_rate(real h, const Vec<D>& v_ij, const Vec<D>& x_ij, real r2) {
    return h * dot(v_ij, x_ij) / (r2 + real(0.01) * h * h);
}

// Monaghan artificial viscosity, Eq. 7: acts only on approaching pairs (v_ij . x_ij < 0).
inline real monaghan_artificial_viscosity(real phi_ij, real c_mean, real rho_mean, real alpha, real beta) {
    if (phi_ij >= 0) return 0;
    return (-alpha * c_mean * phi_ij + beta * phi_ij * phi_ij) / rho_mean;
}

}  // namespace sphcast
