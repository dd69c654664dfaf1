#pragma once
// Monaghan's artificial viscosity, Eq. 7, and the approach rate phi_ij it shares with the
// time step, Eq. 14.
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// phi_ij = h v_ij . x_ij / (|x_ij|^2 + (0.1 h)^2), used by Eqs. 7 and 14.
template <int D, class R>
R approach_rate(real h, const Vec<D, R>& v_ij, const Vec<D, R>& x_ij, R r2) {
    return h * dot(v_ij, x_ij) / (r2 + real(0.01) * h * h);
}

// Eq. 7: acts only on approaching pairs (v_ij . x_ij < 0).
template <class R>
R monaghan_artificial_viscosity(R phi_ij, R c_mean, R rho_mean, real alpha, real beta) {
    return select(phi_ij < 0, (-alpha * c_mean * phi_ij + beta * phi_ij * phi_ij) / rho_mean, R(0));
}

// Eq. 7 in the pressure bracket of Eq. 6, over fluid and inlet neighbours. Reads v_i, rho_i,
// c_i (s.v_i, s.rho_i, s.c_i), v_j, rho_j, m_j; adds to s.acceleration and keeps the largest
// -phi_ij in s.max_approach for the Courant limit of Eq. 14.
struct ArtificialViscosity {
    static constexpr unsigned reads = reads_velocity | reads_density | reads_mass;
    real h = 0, alpha = 0, beta = 0;
    TaitEquationOfState eos;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const Vec<D, R> v_ij = s.v_i - p.of(j.velocity);
        const R phi = approach_rate<D, R>(h, v_ij, p.x_ij, p.r2);
        max_where(p.near, s.max_approach, -phi);
        const R rho_j = p.of(j.density);
        const R pi_ij = monaghan_artificial_viscosity<R>(phi, real(0.5) * (s.c_i + eos.sound_speed(rho_j)),
                                                        real(0.5) * (s.rho_i + rho_j), alpha, beta);
        add_where(p.near, s.acceleration, p.grad_w() * (-p.of(j.mass) * pi_ij));
    }
};

}  // namespace sphcast
