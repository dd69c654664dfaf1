#include "sphcast/run/run_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sphcast/core/error.hpp"

namespace sphcast {

namespace {

constexpr const char* stability_fix =
    "try a smaller numerics.time_step.cfl_factor, keep numerics.artificial_viscosity.enabled and "
    "numerics.mls on, or a smaller inlet velocity";

template <int D>
bool finite_vec(const Vec<D>& v) {
    for (int a = 0; a < D; ++a)
        if (!std::isfinite(v[a])) return false;
    return true;
}

}  // namespace

template <int D>
RunGuard<D>::RunGuard(const Case& c, const ParticleSet<D>& setup, GuardLimits limits)
    : limits_(limits), min_dt_(limits.min_dt_ratio * c.cfl_factor * c.h() / c.c0()) {
    for (int a = 0; a < D; ++a) { lo_[a] = std::numeric_limits<double>::max(); hi_[a] = -lo_[a]; }
    auto include = [&](const auto& x) {
        for (int a = 0; a < D; ++a) { lo_[a] = std::min(lo_[a], double(x[a])); hi_[a] = std::max(hi_[a], double(x[a])); }
    };
    for (const auto& x : setup.position) include(x);
    for (const BoxSpec& box : c.outlets) { include(box.min); include(box.max); }
    double extent = 0;
    for (int a = 0; a < D; ++a) extent = std::max(extent, hi_[a] - lo_[a]);
    const double margin = 0.5 * extent + 10 * c.spacing;
    for (int a = 0; a < D; ++a) { lo_[a] -= margin; hi_[a] += margin; }
}

template <int D>
void RunGuard<D>::fail(const Simulation<D>& sim, std::size_t i, const std::string& what, const std::string& fix) const {
    std::ostringstream msg;
    msg << what << " at t = " << sim.time() << " s (step " << sim.steps() << ")";
    if (i < sim.particles().size()) {
        const auto& x = sim.particles().position[i];
        msg << ", particle " << sim.particles().id[i] << " at (";
        for (int a = 0; a < D; ++a) msg << (a ? ", " : "") << x[a];
        msg << ")";
    }
    msg << ": the run is unstable; " << fix << ". The outputs so far and the last checkpoint are kept";
    throw RunError(msg.str());
}

template <int D>
void RunGuard<D>::check_particles(const Simulation<D>& sim) const {
    const auto& p = sim.particles();
    const double rho0 = sim.model().eos.rho0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (is_wall(p.kind[i])) continue;
        if (!finite_vec<D>(p.position[i]) || !finite_vec<D>(p.velocity[i]) || !std::isfinite(p.density[i]))
            fail(sim, i, "a particle's position, velocity or density is not finite", stability_fix);
        if (!is_fluid(p.kind[i])) continue;
        for (int a = 0; a < D; ++a)
            if (p.position[i][a] < lo_[a] || p.position[i][a] > hi_[a])
                fail(sim, i, "a fluid particle left the domain (far outside the walls)",
                     "check that the walls are closed and thick enough, or " + std::string(stability_fix));
        const double dev = std::abs(p.density[i] / rho0 - 1);
        if (dev > limits_.max_density_deviation) {
            std::ostringstream what;
            what << "the density deviates " << 100 * dev << " % from the rest density (limit "
                 << 100 * limits_.max_density_deviation << " %)";
            fail(sim, i, what.str(), "raise fluid.max_velocity (a stiffer equation of state), or " + std::string(stability_fix));
        }
    }
}

template <int D>
void RunGuard<D>::check_time_step(const Simulation<D>& sim) {
    tiny_steps_ = sim.last_dt() < min_dt_ ? tiny_steps_ + 1 : 0;
    if (tiny_steps_ < limits_.collapse_steps) return;
    std::ostringstream what;
    what << "the time step collapsed to " << sim.last_dt() << " s (below " << min_dt_ << " s for "
         << tiny_steps_ << " steps)";
    fail(sim, std::numeric_limits<std::size_t>::max(), what.str(), stability_fix);
}

template <int D>
void RunGuard<D>::check(const Simulation<D>& sim) {
    check_particles(sim);
    check_time_step(sim);
}

template class RunGuard<2>;
template class RunGuard<3>;

}  // namespace sphcast
