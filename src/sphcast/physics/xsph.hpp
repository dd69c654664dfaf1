#pragma once
// The XSPH velocity correction, Eq. 21 (Monaghan 1989).
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Pair term: eps m_j / rho_mean v_ji W_ij, which moves particle i towards its neighbours'
// mean velocity. (The paper writes v_ij; with v_ij = v_i - v_j the sign must be v_j - v_i
// to smooth.)
template <int D, class R>
Vec<D, R> xsph_correction(real epsilon, R m_j, R rho_mean, const Vec<D, R>& v_ji, R w_ij) {
    return v_ji * (epsilon * m_j * w_ij / rho_mean);
}

// Over fluid and inlet neighbours. Reads v_i, rho_i (s.v_i, s.rho_i), v_j, rho_j, m_j and
// W_ij; adds to s.xsph.
struct Xsph {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_velocity | reads_density | reads_mass;
    real epsilon = 0;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R rho_mean = real(0.5) * (s.rho_i + p.of(j.density));
        add_where(p.near, s.xsph, xsph_correction<D, R>(epsilon, p.of(j.mass), rho_mean, p.of(j.velocity) - s.v_i, p.w));
    }
};

}  // namespace sphcast
