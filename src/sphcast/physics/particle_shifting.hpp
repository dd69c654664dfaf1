#pragma once
// Particle shifting: each melt particle drifts, besides its velocity, down the gradient of the
// particle concentration, so that a disordered or clumped set (the tensile instability of a
// low-dissipation scheme under tension) relaxes towards a uniform one:
//   dx_i/dt += u_s,i,  u_s,i = -A h |v_i| G_i,
//   G_i = sum_j V_j (1 + R (W_ij / W(dp))^4) grad_i W_ij.
// A h |v_i| dt is the diffusion coefficient of Skillen, Lind, Stansby & Rogers (2013), Comput.
// Methods Appl. Mech. Eng. 265 (DualSPHysics' shifting, A = 2); the term in R = 0.2 is the
// anti-clumping term of Sun, Colagrossi, Marrone & Zhang (2017), Comput. Phys. Commun. 215,
// which pushes the closest pairs apart hardest. Walls and the inlet set count in G, so a wall's
// neighbours are not drawn towards it.
// At a free surface the concentration falls for want of neighbours, not for disorder: there
// the shift keeps only its part along the surface (Lind, Xu, Stansby & Rogers 2012, J. Comput.
// Phys. 231; Sun et al. 2017), else it would spread the melt outwards. A particle is on the
// surface where the divergence of position,
//   div r_i = -sum_j V_j x_ij . grad_i W_ij   (the dimension inside the melt),
// falls below a threshold (1.5 in 2D, 2.4 in 3D: between the surface row and the row below it
// on a lattice), with the normal n = grad C / |grad C|, grad C_i = sum_j V_j grad_i W_ij. A
// particle with a surface particle within the support is near the surface; its normal points
// from it to those surface particles, weighted by W.
// The continuity equation sees the shift: the particles move at v + u_s, so Eq. 5 takes
// sum_j m_j (u_s,i - u_s,j) . grad_i W_ij too (the walls' and the inlet's u_s being zero);
// without it the melt's m / rho would stop being the volume its particles take, and a shifted
// melt would spread (in the S-channel by 17 % of the cavity at 98 % full) at its rest density.
#include <cmath>

#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/continuity.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Over fluid, inlet and wall neighbours (pass 1). Reads rho_j, m_j, W_ij; adds to
// s.shift_gradient (G), s.concentration_gradient (grad C) and s.position_divergence.
struct ParticleShifting {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_density | reads_mass;
    real anti_clumping = 0.2f;   // R
    real inverse_w_dp = 0;       // 1 / W(dp)

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R volume = p.of(j.mass) / p.of(j.density);
        const Vec<D, R> grad = p.grad_w() * volume;
        const R ratio = p.w * inverse_w_dp, ratio2 = ratio * ratio;
        add_where(p.near, s.concentration_gradient, grad);
        add_where(p.near, s.shift_gradient, grad * (1 + anti_clumping * ratio2 * ratio2));
        add_where(p.near, s.position_divergence, -volume * p.r2 * p.dw);
    }
};

// Over fluid neighbours (the surface pass). Reads div r_j; adds W_ij of each surface neighbour
// to s.surface_weight and W_ij (x_j - x_i) to s.towards_surface.
struct TowardsFreeSurface {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_position_divergence;
    real threshold = 1.5f;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const auto on_surface = p.near && p.of(j.position_divergence) < threshold;
        add_where(on_surface, s.surface_weight, p.w);
        add_where(on_surface, s.towards_surface, p.x_ij * (-p.w));
    }
};

// Over fluid neighbours (Shifts: their u_s) and walls and inlet (at u_s = 0), after u_s is
// known. Reads m_j; adds the shift's part of Eq. 5 to s.density_rate.
template <bool Shifts>
struct ShiftInContinuity {
    static constexpr unsigned reads = reads_mass | (Shifts ? reads_shifting_velocity : 0u);

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        Vec<D, R> relative = s.shift_i;
        if constexpr (Shifts) relative = relative - p.of(j.shifting_velocity);
        add_where(p.near, s.density_rate, continuity_density_rate(p.of(j.mass), relative, p.grad_w()));
    }
};

// The shifting velocity -A h |v| G.
template <int D>
Vec<D> shifting_velocity(real a_h, const Vec<D>& v, const Vec<D>& g) {
    return g * (-a_h * std::sqrt(dot(v, v)));
}

// u without its part along the normal n (not unit); zero where n is zero (surfaces on every
// side: no direction along them is known).
template <int D>
Vec<D> along_surface(const Vec<D>& u, const Vec<D>& normal) {
    const real n2 = dot(normal, normal);
    if (!(n2 > 0)) return Vec<D>{};
    return u - normal * (dot(u, normal) / n2);
}

}  // namespace sphcast
