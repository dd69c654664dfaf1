#pragma once
// No-slip walls by velocity extrapolation (after Morris, Fox & Zhu 1997): each wall particle
// carries the fluid velocity continued linearly through zero at the wall surface,
//   v_w = -sum_j W_wj (d_w / d_j) v_j / sum_j W_wj   over fluid neighbours j,
// where d_w is the wall particle's depth behind the surface and d_j the fluid particle's
// distance in front of it. The strain rate of Eq. 6 then sees a smooth velocity field across
// the wall instead of a kink, so the wall stress is right. Walls here are at rest.
//
// Wall particles deeper than the kernel support from any fluid (weight 0 in the first pass)
// continue the profile of the shallower wall particles that did see fluid:
//   v_w = sum_k W_wk (d_w / d_k) v_k / sum_k W_wk.
#include <algorithm>

#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// First pass, over the fluid around wall particle w. Reads d_w and n_w (s.depth, s.normal),
// v_j; adds to s.sum and s.weight. min_distance bounds d_j from below, so a fluid particle
// pressed against the wall does not give an unbounded ratio d_w / d_j.
struct NoSlipFromFluid {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_velocity;
    real min_distance = 0;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& f) const {
        const R front = max_of(R(min_distance), -dot(p.x_ij, s.normal) - s.depth);
        add_where(p.near, s.sum, p.of(f.velocity) * (-(p.w * s.depth / front)));
        add_where(p.near, s.weight, p.w);
    }
};

// Second pass, over the wall particles k that saw fluid in the first one and lie in front
// of the surface's back (d_k > 0): v_k already carries -(d_k/d_j) v_j, so scaling by
// d_w / d_k continues the same straight profile.
struct NoSlipFromWalls {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_velocity | reads_wall_depth | reads_sees_fluid;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& k) const {
        const R d_k = p.of(k.wall_depth);
        const auto seeing = p.near && p.of(k.sees_fluid) > 0 && d_k > 0;
        add_where(seeing, s.sum, p.of(k.velocity) * (p.w * s.depth / select(seeing, d_k, R(1))));
        add_where(seeing, s.weight, p.w);
    }
};

}  // namespace sphcast
