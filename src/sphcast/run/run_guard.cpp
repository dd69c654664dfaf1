#include "sphcast/run/run_guard.hpp"

#include <algorithm>
#include <array>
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
RunGuard<D>::RunGuard(const Case& c, const Particles<D>& setup, const Distribution<D>* across, GuardLimits limits)
    : limits_(limits), min_dt_(limits.min_dt_ratio * c.cfl_factor * c.h() / c.c0()) {
    for (int a = 0; a < D; ++a) { lo_[a] = std::numeric_limits<double>::max(); hi_[a] = -lo_[a]; }
    auto include = [&](const auto& x) {
        for (int a = 0; a < D; ++a) { lo_[a] = std::min(lo_[a], double(x[a])); hi_[a] = std::max(hi_[a], double(x[a])); }
    };
    setup.for_each_group([&](const ParticleGroup& g) {
        for (std::size_t i = 0; i < g.size(); ++i) include(vector_at<D>(g, "position", i));
    });
    for (const BoxSpec& box : c.outlets) { include(box.min); include(box.max); }
    if (across) box_across(*across, lo_, hi_);
    double extent = 0;
    for (int a = 0; a < D; ++a) extent = std::max(extent, hi_[a] - lo_[a]);
    const double margin = 0.5 * extent + 10 * c.spacing;
    for (int a = 0; a < D; ++a) { lo_[a] -= margin; hi_[a] += margin; }
}

template <int D>
void RunGuard<D>::fail(const Simulation<D>& sim, const ParticleGroup* g, std::size_t i, const std::string& what,
                       const std::string& fix) const {
    std::ostringstream msg;
    msg << what << " at t = " << sim.time() << " s (step " << sim.steps() << ")";
    if (g) {
        const Vec<D> x = vector_at<D>(*g, "position", i);
        msg << ", particle " << integer_field<std::uint32_t>(*g, "id")[i] << " at (";
        for (int a = 0; a < D; ++a) msg << (a ? ", " : "") << x[a];
        msg << ")";
    }
    msg << ": the run is unstable; " << fix << ". The outputs so far and the last checkpoint are kept";
    throw RunError(msg.str());
}

template <int D>
void RunGuard<D>::check_particles(const Simulation<D>& sim) const {
    const Particles<D>& p = sim.particles();
    const double rho0 = sim.config().rest_density;
    for (const ParticleGroup* g : {&p.fluid, &p.inlet}) {
        const VectorRef<D> x = vector_field<D>(*g, "position"), v = vector_field<D>(*g, "velocity");
        const float* density = g->scalar_data("density");
        for (std::size_t i = 0; i < g->size(); ++i)
            if (!finite_vec<D>(x[i]) || !finite_vec<D>(v[i]) || !std::isfinite(density[i]))
                fail(sim, g, i, "a particle's position, velocity or density is not finite", stability_fix);
    }
    const VectorRef<D> x = vector_field<D>(p.fluid, "position");
    const float* density = p.fluid.scalar_data("density");
    for (std::size_t i = 0; i < p.fluid.size(); ++i) {
        for (int a = 0; a < D; ++a)
            if (x.c[a][i] < lo_[a] || x.c[a][i] > hi_[a])
                fail(sim, &p.fluid, i, "a fluid particle left the domain (far outside the walls)",
                     "check that the walls are closed and thick enough, or " + std::string(stability_fix));
        const double dev = std::abs(density[i] / rho0 - 1);
        if (dev > limits_.max_density_deviation) {
            std::ostringstream what;
            what << "the density deviates " << 100 * dev << " % from the rest density (limit "
                 << 100 * limits_.max_density_deviation << " %)";
            fail(sim, &p.fluid, i, what.str(), "raise fluid.max_velocity (a stiffer equation of state), or " + std::string(stability_fix));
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
    fail(sim, nullptr, 0, what.str(), stability_fix);
}

template <int D>
void RunGuard<D>::check(const Simulation<D>& sim) {
    check_particles(sim);
    check_time_step(sim);
}

template class RunGuard<2>;
template class RunGuard<3>;

}  // namespace sphcast
