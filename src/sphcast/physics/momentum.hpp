#pragma once
// The momentum equation, Eq. 6, in its symmetric SPH form: a pressure part and the physical
// viscous part on the shear strain rate (physics/strain_rate.hpp). The artificial viscosity
// Pi_ij of the pressure bracket is its own term (physics/artificial_viscosity.hpp).
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Pressure part of Eq. 6: -m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij.
template <int D, class R>
Vec<D, R> pressure_acceleration(R m_j, R p_over_rho2_i, R p_over_rho2_j, R pi_ij, const Vec<D, R>& grad_w) {
    return grad_w * (-m_j * (p_over_rho2_i + p_over_rho2_j + pi_ij));
}

// Physical viscous part of Eq. 6: m_j (mu_i eps_i^ab / rho_i^2 + mu_j eps_j^ab / rho_j^2) dW/dx^b.
template <int D, class R>
Vec<D, R> viscous_acceleration(R m_j, R mu_over_rho2_i, const SymTensor<D, R>& eps_i, R mu_over_rho2_j,
                               const SymTensor<D, R>& eps_j, const Vec<D, R>& grad_w) {
    Vec<D, R> acc{};
    for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b)
            acc[a] += (mu_over_rho2_i * eps_i(a, b) + mu_over_rho2_j * eps_j(a, b)) * grad_w[b];
    return acc * m_j;
}

// Eq. 6, pressure part, over fluid and inlet neighbours, and over walls that carry the fluid's
// extrapolated pressure. Reads p_i / rho_i^2 (s.p_over_rho2_i), p_j, rho_j, m_j; adds to
// s.acceleration.
struct PressureGradient {
    static constexpr unsigned reads = reads_density | reads_pressure | reads_mass;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R rho_j = p.of(j.density);
        add_where(p.near, s.acceleration,
                  pressure_acceleration<D, R>(p.of(j.mass), R(s.p_over_rho2_i), p.of(j.pressure) / (rho_j * rho_j), R(0), p.grad_w()));
    }
};

// Eq. 6, viscous part. Reads mu_i / rho_i^2 and eps_i (s.mu_over_rho2_i, s.eps_i), rho_j, m_j
// and eps_j; adds to s.acceleration. mu_j is one dynamic viscosity for the group, or with
// PerParticle each neighbour's own (the melt's in its freezing range, physics/mushy_viscosity.hpp).
template <bool PerParticle = false>
struct ViscousStress {
    static constexpr unsigned reads = reads_density | reads_mass | reads_strain_rate | (PerParticle ? reads_viscosity : 0u);
    real mu = 0;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R rho_j = p.of(j.density);
        R mu_j = mu;
        if constexpr (PerParticle) mu_j = p.of(j.viscosity);
        add_where(p.near, s.acceleration,
                  viscous_acceleration<D, R>(p.of(j.mass), R(s.mu_over_rho2_i), s.eps_i, mu_j / (rho_j * rho_j),
                                             p.of(j.strain_rate), p.grad_w()));
    }
};

}  // namespace sphcast
