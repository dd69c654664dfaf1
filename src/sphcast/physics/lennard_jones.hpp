#pragma once
// The paper's repulsive boundary force, Eq. 9, after Lennard-Jones.
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

struct LennardJonesWall {
    real strength = 0;  // D of Eq. 9 [m^2/s^2]
    real r0 = 0;        // cut-off distance, the initial particle spacing
    int n1 = 12;
    int n2 = 4;
};

template <class R>
R int_pow(R x, int n) {
    R r = 1;
    for (; n > 0; --n) r *= x;
    return r;
}

// Force per unit mass on particle i from wall particle j, Eq. 9:
// D [(r0/r)^n1 - (r0/r)^n2] x_ij / r^2 for 0 < r < r0, zero elsewhere.
template <int D, class R = real>
Vec<D, R> lennard_jones_wall_force(const LennardJonesWall& lj, const Vec<D, R>& x_ij, R r2) {
    const auto inside = (r2 < lj.r0 * lj.r0) && (r2 > 0);
    const R q = lj.r0 / sqrt_of(select(inside, r2, R(1)));
    const R f = select(inside, lj.strength * (int_pow(q, lj.n1) - int_pow(q, lj.n2)) / r2, R(0));
    return x_ij * f;
}

// Eq. 9 from every wall particle. Adds to s.acceleration.
struct WallRepulsion {
    static constexpr unsigned reads = 0;
    LennardJonesWall lj;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>&) const {
        add_where(p.near, s.acceleration, lennard_jones_wall_force<D, R>(lj, p.x_ij, p.r2));
    }
};

// Eq. 9 from the inlet's control row only (Sec. 4.1.2): it stops the fluid flowing back.
struct InletRepulsion {
    static constexpr unsigned reads = reads_control_row;
    LennardJonesWall lj;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        add_where(p.near && p.of(j.control_row) > 0, s.acceleration, lennard_jones_wall_force<D, R>(lj, p.x_ij, p.r2));
    }
};

}  // namespace sphcast
