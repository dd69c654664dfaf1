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
#include <cmath>

#include "sphcast/core/particle_group.hpp"
#include "sphcast/neighbours/pair.hpp"

namespace sphcast {

// What the thermal terms read of a neighbour group: its temperature and particle volumes.
template <int D>
struct ThermalView {
    std::size_t size = 0;
    VectorRef<D> position;
    ScalarRef temperature, volume;
    ScalarRef contact;  // C_j of a held die's face particle (InterfaceExchange)

    static constexpr unsigned reads_temperature = 1, reads_volume = 2, reads_contact = 4;
    template <class Self, class F>
    static void columns_of(Self& v, unsigned reads, F&& f) {
        if (reads & reads_temperature) f(v.temperature.v);
        if (reads & reads_volume) f(v.volume.v);
        if (reads & reads_contact) f(v.contact.v);
    }
    template <class F> void for_each_column(unsigned reads, F&& f) { columns_of(*this, reads, f); }
    template <class F> void for_each_column(unsigned reads, F&& f) const { columns_of(*this, reads, f); }
    static constexpr int columns(unsigned reads) { return (reads & 1 ? 1 : 0) + (reads & 2 ? 1 : 0) + (reads & 4 ? 1 : 0); }
};

// One particle's sums in a thermal pass.
template <int D, class R>
struct ThermalSums {
    R t_i;
    R conduction{};        // sum_j V_j k_ij (T_i - T_j) F_ij; dH_i/dt = conduction / rho_i
    R filled{};    // F_j of a face particle (FaceWetting)
    R exchange{};  // sum_j C_j W_ij over a held die's face (InterfaceExchange)
};

struct HeatConduction {
    static constexpr unsigned reads = ThermalView<1>::reads_temperature | ThermalView<1>::reads_volume;
    real k_ij = 0;  // 4 k_i k_j / (k_i + k_j) of the two groups' materials
    real eta2 = 0;  // 0.01 h^2

    static real pair_conductivity(double k_i, double k_j) { return real(4 * k_i * k_j / (k_i + k_j)); }

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const ThermalView<D>& j) const {
        const R f_ij = p.laplacian_factor(eta2);
        add_where(p.near, s.conduction, k_ij * p.of(j.volume) * (s.t_i - p.of(j.temperature)) * f_ij);
    }
};

// A die held at T_die behind an interface coefficient h_c (it does not conduct): each particle j
// of the die's face stands for a patch of area a_j = V_j / dp and gives the melt within its
// reach h_c a_j w_j (T_i - T_die), shared out by kernel weight:
//   Q_i = V_i (T_i - T_die) sum_j C_j W_ij,   C_j = h_c a_j w_j / F_j,   F_j = sum_k V_k W_kj,
// so a wetted patch passes h_c a_j (Tbar_j - T_die) at whatever distance the melt keeps from
// the face (SPH melt stands off walls by a fraction of dp where its pressure meets their
// repulsion; a sum over the melt's side of the face alone would lose that fraction's share of the area). w_j =
// min(1, 2 F_j / F_wet) is the patch's wetting: whole once the melt within reach is half that of
// a filled flat face, F_wet; a droplet in reach of a patch takes a share of its heat, not all.
struct FaceWetting {  // F_j, over the melt: a pass of the face's particles
    static constexpr unsigned reads = ThermalView<1>::reads_volume;
    static constexpr bool needs_w = true;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const ThermalView<D>& j) const {
        add_where(p.near, s.filled, p.of(j.volume) * p.w);
    }
};

struct InterfaceExchange {  // sum_j C_j W_ij, over the face: the melt's pass
    static constexpr unsigned reads = ThermalView<1>::reads_contact;
    static constexpr bool needs_w = true;
    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const ThermalView<D>& j) const {
        add_where(p.near, s.exchange, p.of(j.contact) * p.w);
    }
};

// F_wet: sum_k V_k W_k over a melt lattice of spacing dp filling the half-space one spacing
// in front of a face particle.
template <class Kernel, int D>
double filled_face_fraction(const Kernel& kernel, double dp) {
    const int reach = int(std::ceil(kernel.support() / dp)) + 1;
    double sum = 0;
    const int lateral = D == 3 ? reach : 0;
    for (int m = 1; m <= reach; ++m)
        for (int k = -reach; k <= reach; ++k)
            for (int l = -lateral; l <= lateral; ++l) {
                const double r = dp * std::sqrt(double(m * m + k * k + l * l));
                sum += std::pow(dp, D) * double(kernel.value(real(r)));
            }
    return sum;
}

}  // namespace sphcast
