#pragma once
// Heat conduction between particles, and the heat a melt particle gives a die held at its
// temperature through an interface coefficient.
//
// Cleary & Monaghan (1999), J. Comput. Phys. 148, Eq. (2.8):
//   dH_i/dt = 1/rho_i sum_j V_j k_ij (T_i - T_j) x_ij . grad_i W_ij / (r_ij^2 + eta^2),
//   k_ij = 4 k_i k_j / (k_i + k_j)  (twice the harmonic mean),  eta^2 = 0.01 h^2,
// with V_j = m_j / rho_j. The harmonic mean keeps the heat flux continuous across a jump in
// conductivity (melt against die); the pair sum is antisymmetric, so m_i dH_i/dt + m_j dH_j/dt
// = 0 and conduction keeps the total enthalpy exactly. k_ij is one number per pair of groups
// (each material has one conductivity), given to the term.
#include "sphcast/core/particle_group.hpp"
#include "sphcast/neighbours/pair.hpp"

namespace sphcast {

// What the thermal terms read of a neighbour group: its temperature and particle volumes.
template <int D>
struct ThermalView {
    std::size_t size = 0;
    VectorRef<D> position;
    ScalarRef temperature, volume;

    static constexpr unsigned reads_temperature = 1, reads_volume = 2;
    template <class Self, class F>
    static void columns_of(Self& v, unsigned reads, F&& f) {
        if (reads & reads_temperature) f(v.temperature.v);
        if (reads & reads_volume) f(v.volume.v);
    }
    template <class F> void for_each_column(unsigned reads, F&& f) { columns_of(*this, reads, f); }
    template <class F> void for_each_column(unsigned reads, F&& f) const { columns_of(*this, reads, f); }
    static constexpr int columns(unsigned reads) { return (reads & 1 ? 1 : 0) + (reads & 2 ? 1 : 0); }
};

// One particle's sums in a thermal pass.
template <int D, class R>
struct ThermalSums {
    R t_i;
    R conduction{};        // sum_j V_j k_ij (T_i - T_j) F_ij; dH_i/dt = conduction / rho_i
    Vec<D, R> wall_side{};  // sum over a held die's particles of V_j grad_i W_ij (InterfaceArea)
};

struct HeatConduction {
    static constexpr unsigned reads = ThermalView<1>::reads_temperature | ThermalView<1>::reads_volume;
    real k_ij = 0;  // 4 k_i k_j / (k_i + k_j) of the two groups' materials
    real eta2 = 0;  // 0.01 h^2

    static real pair_conductivity(double k_i, double k_j) { return real(4 * k_i * k_j / (k_i + k_j)); }

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const ThermalView<D>& j) const {
        const R f_ij = p.r2 * p.dw / (p.r2 + eta2);  // x_ij . grad_i W_ij / (r^2 + eta^2)
        add_where(p.near, s.conduction, k_ij * p.of(j.volume) * (s.t_i - p.of(j.temperature)) * f_ij);
    }
};

// A melt particle's share of the die's surface, for a die held at its temperature behind an
// interface coefficient h_c: the heat it loses is h_c A_i (T_i - T_die), with
//   A_i = 2 V_i |sum_j V_j grad_i W_ij|  over the die's particles.
// The die's kernel fraction Gamma_i = sum_j V_j W_ij falls from 1/2 on the die's face to 0 a
// support away, so over a column of melt of unit cross-section sum_i V_i |grad Gamma| = 1/2:
// the A_i of the particles along a face add up to its area (a corner's particles see more).
// Needs the die's particles to fill a support behind its face, as its wall layers do.
struct InterfaceArea {
    static constexpr unsigned reads = ThermalView<1>::reads_volume;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const ThermalView<D>& j) const {
        const R v_j = p.of(j.volume);
        for (int a = 0; a < D; ++a) add_where(p.near, s.wall_side[a], v_j * p.dw * p.x_ij[a]);
    }
};

}  // namespace sphcast
