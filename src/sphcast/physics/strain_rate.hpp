#pragma once
// The SPH shear strain rate tensor that the viscous term of Eq. 6 reads (Liu & Liu 2003):
// eps^ab_i = sum_j V_j (v_ji^b dW/dx^a + v_ji^a dW/dx^b) - 2/3 delta^ab sum_j V_j v_ji . grad W,
// with V_j = m_j / rho_j. The trace part is taken out once per particle by strain_rate_finish.
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

template <int D, class R, class M>
void strain_rate_accumulate(const M& near, SymTensor<D, R>& eps, R& divergence, R volume_j, const Vec<D, R>& v_ji,
                            const Vec<D, R>& grad_w) {
    for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b)
            add_where(near, eps.c[sym_index<D>(a, b)], volume_j * (v_ji[b] * grad_w[a] + v_ji[a] * grad_w[b]));
    add_where(near, divergence, volume_j * dot(v_ji, grad_w));
}

// Removes the trace (2/3 div v on the diagonal) so eps is the deviatoric shear strain rate.
template <int D>
SymTensor<D> strain_rate_finish(SymTensor<D> eps, real divergence) {
    for (int a = 0; a < D; ++a) eps.c[a] -= real(2.0 / 3.0) * divergence;
    return eps;
}

// Reads v_i (s.v_i), v_j, m_j and rho_j; adds to s.strain and s.divergence.
struct StrainRate {
    static constexpr unsigned reads = reads_velocity | reads_mass | reads_density;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        strain_rate_accumulate<D>(p.near, s.strain, s.divergence, p.of(j.mass) / p.of(j.density),
                                  p.of(j.velocity) - s.v_i, p.grad_w());
    }

    // The sums folded over the lanes, trace removed.
    template <int D, class R>
    static SymTensor<D> finish(const SymTensor<D, R>& strain, const R& divergence) {
        SymTensor<D> eps;
        for (int k = 0; k < sym_size<D>; ++k) eps.c[k] = total(strain.c[k]);
        return strain_rate_finish<D>(eps, total(divergence));
    }
};

}  // namespace sphcast
