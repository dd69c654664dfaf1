#pragma once
#include "sphcast/core/vec.hpp"

namespace sphcast {

// Pressure part of the symmetric momentum equation, Eq. 6, with the artificial
// viscosity Pi_ij of Eq. 7: -m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij.
template <int D>
inline Vec<D> pressure_acceleration(real m_j, real p_over_rho2_i, real p_over_rho2_j, real pi_ij,
                                    const Vec<D>& grad_w) {
    return grad_w * (-m_j * (p_over_rho2_i + p_over_rho2_j + pi_ij));
}

// Physical viscous part of Eq. 6: m_j (mu_i eps_i^ab / rho_i^2 + mu_j eps_j^ab / rho_j^2) dW/dx^b.
template <int D>
inline Vec<D> viscous_acceleration(real m_j, real mu_over_rho2_i, const SymTensor<D>& eps_i,
                                   real mu_over_rho2_j, const SymTensor<D>& eps_j, const Vec<D>& grad_w) {
    Vec<D> acc{};
    for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b)
            acc[a] += (mu_over_rho2_i * eps_i(a, b) + mu_over_rho2_j * eps_j(a, b)) * grad_w[b];
    return acc * m_j;
}

}  // namespace sphcast
