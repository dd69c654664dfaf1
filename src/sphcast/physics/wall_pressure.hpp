#pragma once
// Walls that push with pressure: each wall particle (and each inlet particle) carries the
// pressure of the fluid around it, Shepard-interpolated with the hydrostatic correction
// (Adami, Hu & Adams 2012),
//   p_w = sum_f W_wf (p_f + rho_f g . x_wf) / sum_f W_wf,  clipped at zero,
// and the density that the Tait equation (Eq. 8) gives for it. The fluid then feels the wall
// through the pressure part of Eq. 6 and the continuity equation, not only Eq. 9.
#include <algorithm>

#include "sphcast/neighbours/pair.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Over the fluid around a wall particle i. Reads p_f, rho_f and W_if; adds to s.sum, s.weight.
template <int D>
struct ExtrapolatedPressure {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_pressure | reads_density;
    Vec<D> gravity{};

    template <class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& f) const {
        add_where(p.near, s.sum, p.w * (p.of(f.pressure) + p.of(f.density) * dot(broadcast<R>(gravity), p.x_ij)));
        add_where(p.near, s.weight, p.w);
    }

    // The wall's pressure and density from the folded sums.
    template <class R>
    static std::pair<real, real> finish(const R& sum, const R& weight, const TaitEquationOfState& eos) {
        const real w = total(weight);
        const real pressure = w > 0 ? std::max(real(0), total(sum) / w) : real(0);
        return {pressure, eos.density_for_pressure(pressure)};
    }
};

}  // namespace sphcast
