#pragma once
// Continuity equation, Eq. 5: d rho_i / dt = sum_j m_j v_ij . grad_i W_ij.
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

template <int D, class R>
R continuity_density_rate(R m_j, const Vec<D, R>& v_ij, const Vec<D, R>& grad_w) {
    return m_j * dot(v_ij, grad_w);
}

// Eq. 5 over neighbours that move (fluid, inlet). Reads v_i (s.v_i), v_j and m_j; adds to
// s.density_rate.
struct Continuity {
    static constexpr unsigned reads = reads_velocity | reads_mass;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        add_where(p.near, s.density_rate, continuity_density_rate(p.of(j.mass), s.v_i - p.of(j.velocity), p.grad_w()));
    }
};

// Eq. 5 against walls that push with pressure (physics/wall_pressure.hpp): the fluid
// approaching them is compressed. Walls are at rest (their velocity field holds the no-slip
// extrapolation, used for shear only), so v_ij = v_i.
struct ContinuityAgainstWalls {
    static constexpr unsigned reads = reads_mass;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        add_where(p.near, s.density_rate, continuity_density_rate(p.of(j.mass), s.v_i, p.grad_w()));
    }
};

}  // namespace sphcast
