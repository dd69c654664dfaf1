#pragma once
#include "sphcast/core/vec.hpp"

namespace sphcast {

// Pair term of the continuity density rate, Eq. 5: m_j v_ij . grad_i W_ij.
template <int D>
inline real continuity_density_rate(real m_j, const Vec<D>& v_ij, const Vec<D>& grad_w) {
    return m_j * dot(v_ij, grad_w);
}

}  // namespace sphcast
