#pragma once
#include "sphcast/core/vec.hpp"

namespace sphcast {

// Pair term of the XSPH velocity correction, Eq. 21 (Monaghan 1989):
// eps m_j / rho_mean v_ji W_ij, which moves particle i towards its neighbours' mean velocity.
// (The paper writes v_ij; with v_ij = v_i - v_j the sign must be v_j - v_i to smooth.)
template <int D>
inline Vec<D> xsph_correction(real epsilon, real m_j, real rho_mean, const Vec<D>& v_ji, real w_ij) {
    return v_ji * (epsilon * m_j * w_ij / rho_mean);
}

}  // namespace sphcast
