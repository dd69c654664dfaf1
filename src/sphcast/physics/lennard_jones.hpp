#pragma once
#include "sphcast/core/vec.hpp"

namespace sphcast {

struct LennardJonesWall {
    real strength = 0;  // D of Eq. 9 [m^2/s^2]
    real r0 = 0;        // cut-off distance, the initial particle spacing
    int n1 = 12;
    int n2 = 4;
};

inline real int_pow(real x, int n) {
    real r = 1;
    for (; n > 0; --n) r *= x;
    return r;
}

// Repulsive wall force per unit mass on particle i from wall particle j, Eq. 9:
// D [(r0/r)^n1 - (r0/r)^n2] x_ij / r^2 for r <= r0, zero beyond.
template <int D>
inline Vec<D> lennard_jones_wall_force(const LennardJonesWall& lj, const Vec<D>& x_ij, real r2) {
    if (r2 >= lj.r0 * lj.r0 || r2 <= 0) return Vec<D>{};
    const real q = lj.r0 / std::sqrt(r2);
    return x_ij * (lj.strength * (int_pow(q, lj.n1) - int_pow(q, lj.n2)) / r2);
}

}  // namespace sphcast
