#pragma once
// The physical viscous term of the momentum equation in the form of Morris, Fox & Zhu (1997),
// J. Comput. Phys. 136, Eq. (8), on Brookshaw's Laplacian (neighbours/pair.hpp):
//   dv_i/dt += sum_j m_j (mu_i + mu_j) / (rho_i rho_j) v_ij x_ij . grad_i W_ij / (r_ij^2 + eta^2),
// with v_ij = v_i - v_j and eta^2 = 0.01 h^2; for one viscosity it tends to (mu / rho) nabla^2 v.
// Beside the paper's Eq. 6 on the strain rate (physics/momentum.hpp) it reads only the
// neighbours' velocities, so it rides in the melt's first pass: no strain-rate tensors, no
// second pass over the neighbours. The pair sum is antisymmetric (momentum is kept exactly).
// It drops the paper's bulk part (the strain rate's trace is taken out there too), so the two
// differ only where the flow is compressed, which a weakly compressible melt keeps within 1 %.
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Reads mu_i, rho_i and v_i (s.mu_i, s.rho_i, s.v_i), v_j, m_j and rho_j; adds to
// s.acceleration. mu_j is one dynamic viscosity for the group, or with PerParticle each
// neighbour's own (the melt's in its freezing range, physics/mushy_viscosity.hpp).
template <bool PerParticle = false>
struct LaminarViscosity {
    static constexpr unsigned reads = reads_velocity | reads_mass | reads_density | (PerParticle ? reads_viscosity : 0u);
    real mu = 0;    // the group's viscosity [Pa s]
    real eta2 = 0;  // 0.01 h^2

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        R mu_j = mu;
        if constexpr (PerParticle) mu_j = p.of(j.viscosity);
        const R weight = p.of(j.mass) * (R(s.mu_i) + mu_j) / (R(s.rho_i) * p.of(j.density)) * p.laplacian_factor(eta2);
        add_where(p.near, s.acceleration, (s.v_i - p.of(j.velocity)) * weight);
    }
};

}  // namespace sphcast
