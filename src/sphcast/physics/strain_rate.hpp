#pragma once
#include "sphcast/core/vec.hpp"

namespace sphcast {

// Pair term of the SPH shear strain rate tensor used by Eq. 6 (Liu & Liu 2003):
// eps^ab_i = sum_j V_j (v_ji^b dW/dx^a + v_ji^a dW/dx^b) - 2/3 delta^ab sum_j V_j v_ji . grad W,
// with V_j = m_j / rho_j. The trace part is added once per particle by strain_rate_finish.
template <int D>
inline void strain_rate_accumulate(SymTensor<D>& eps, real& divergence, real volume_j,
                                   const Vec<D>& v_ji, const Vec<D>& grad_w) {
    for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b)
            eps.c[sym_index<D>(a, b)] += volume_j * (v_ji[b] * grad_w[a] + v_ji[a] * grad_w[b]);
    divergence += volume_j * dot(v_ji, grad_w);
}

// Removes the trace (2/3 div v on the diagonal) so eps is the deviatoric shear strain rate.
template <int D>
inline void strain_rate_finish(SymTensor<D>& eps, real divergence) {
    for (int a = 0; a < D; ++a) eps.c[a] -= real(2.0 / 3.0) * divergence;
}

}  // namespace sphcast
