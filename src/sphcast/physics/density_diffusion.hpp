#pragma once
// Density diffusion in the continuity equation (delta-SPH), added to Eq. 5:
//   D_i = 2 delta h c0 sum_j (rho_i - rho_j - (rho_i - rho_j)^H) x_ij . grad_i W_ij / (r_ij^2 + eta^2) V_j,
// with V_j = m_j / rho_j and eta = 0.1 h. It damps the density noise that the continuity
// equation lets grow on a disordered particle set (the pressure noise of the paper's Fig. 5)
// without the shear dissipation of an artificial viscosity.
//   Molteni & Colagrossi (2009), Comput. Phys. Commun. 180: the hydrostatic part (rho)^H = 0.
//   Fourtakas, Dominguez, Vacondio & Rogers (2019), Comput. Fluids 190: the part of the density
//   difference that hydrostatic equilibrium requires is taken out, so a column at rest is not
//   diffused out of its equilibrium (DualSPHysics' DensityDT = 2). At rest p_i - p_j =
//   rho0 g . x_ij, so through Eq. 8 linearised about rho0, (rho_i - rho_j)^H = rho0 g . x_ij / c0^2
//   (the paper's (1 + rho0 g z / B)^(1/gamma) - 1 to a relative 1e-4 at the kernel scale).
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Over fluid and inlet neighbours. Reads rho_i (s.rho_i), rho_j, m_j; adds to s.density_rate.
template <int D, bool Hydrostatic>
struct DensityDiffusion {
    static constexpr unsigned reads = reads_density | reads_mass;
    real delta = 0.1f, h = 0, c0 = 0;
    Vec<D> gravity{};
    TaitEquationOfState eos;

    template <class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R rho_j = p.of(j.density);
        R difference = s.rho_i - rho_j;
        if constexpr (Hydrostatic) difference -= (eos.rho0 / (eos.c0 * eos.c0)) * dot(broadcast<R>(gravity), p.x_ij);
        const R flux = (2 * delta * h * c0) * difference * p.r2 * p.dw / (p.r2 + laplacian_eta2(h)) * (p.of(j.mass) / rho_j);
        add_where(p.near, s.density_rate, flux);
    }
};

}  // namespace sphcast
