#pragma once
// The low-dissipation Riemann solver of Zhang, Hu & Adams (2017), J. Comput. Phys. 335:
// each pair is a one-dimensional Riemann problem along e_ij (from i to j) between the left
// state (rho_i, U_L = v_i . e_ij, p_i) and the right one (rho_j, U_R = v_j . e_ij, p_j). Its
// linearised (acoustic) solution replaces the pressure, the artificial viscosity and the
// velocity of Eqs. 5 and 6:
//   d rho_i / dt = 2 rho_i sum_j V_j (v_i - v*_ij) . grad_i W_ij,
//   dv_i / dt    = -2 sum_j m_j P*_ij / (rho_i rho_j) grad_i W_ij,
//   P* = (p_i + p_j) / 2 + beta rho c (U_L - U_R) / 2,  beta = min(3 max(U_L - U_R, 0) / c, 1),
//   U* = (U_L + U_R) / 2 + (p_i - p_j - rho0 g . x_ij) / (2 rho c),
//   v* = U* e_ij + (v_i + v_j) / 2 - (U_L + U_R) e_ij / 2,
// with rho and c the pair's means. The limiter beta switches the dissipation off where the
// pair separates and keeps it small where it closes slowly, so a shear layer is not damped
// like syrup, while acoustic noise still is. The pressure difference in U* is a mass flux
// down the pressure gradient; under gravity the part of it that hydrostatic equilibrium
// requires, rho0 g . x_ij, is taken out, as Fourtakas et al. (2019) do for density diffusion
// (physics/density_diffusion.hpp): with it in, a tank at rest drains its lower rows' density
// upwards and went unstable within 0.4 s.
#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Over fluid and inlet neighbours. Reads v_i, rho_i, p_i, c_i (s.v_i, s.rho_i, s.p_i, s.c_i),
// v_j, rho_j, p_j, m_j; adds to s.density_rate and s.acceleration.
template <int D>
struct RiemannFlux {
    static constexpr unsigned reads = reads_velocity | reads_density | reads_pressure | reads_mass;
    TaitEquationOfState eos;
    Vec<D> gravity{};

    template <class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R rho_j = p.of(j.density), p_j = p.of(j.pressure), m_j = p.of(j.mass);
        const Vec<D, R> v_j = p.of(j.velocity);
        const R r = select(p.near, p.r, R(1));  // no division by zero in the empty lanes
        const Vec<D, R> e = p.x_ij * (R(-1) / r);
        const R u_left = dot(s.v_i, e), u_right = dot(v_j, e);
        const R rho = real(0.5) * (s.rho_i + rho_j), c = real(0.5) * (s.c_i + eos.sound_speed(rho_j));
        const R closing = u_left - u_right;
        const R beta = select(closing > 0, min_of(3 * closing / c, R(1)), R(0));
        const R p_star = real(0.5) * (s.p_i + p_j) + real(0.5) * beta * rho * c * closing;
        const R dynamic = s.p_i - p_j - eos.rho0 * dot(broadcast<R>(gravity), p.x_ij);
        const R u_star = real(0.5) * (u_left + u_right) + dynamic / (2 * rho * c);
        // grad_i W = x_ij dw = -r dw e: only the components along e enter the dot products.
        const R grad = -r * p.dw;
        add_where(p.near, s.density_rate, 2 * s.rho_i * (m_j / rho_j) * (u_left - u_star) * grad);
        add_where(p.near, s.acceleration, e * (-2 * m_j * p_star / (s.rho_i * rho_j) * grad));
    }
};

}  // namespace sphcast
