#pragma once
// Stops a run that has gone bad before it wastes hours or overwrites good outputs with
// garbage. After each step it looks for
//  - NaN or Inf in a fluid or inlet particle's position, velocity or density;
//  - fluid far outside the box of the set-up (walls, fluid, inlet, outlets), grown by half
//    its largest extent: particles that escaped through a wall;
//  - a density deviation |rho/rho0 - 1| above max_density_deviation (50 %: the EOS keeps
//    it near 1 %, and even the last pockets closing at the end of a fill stay near 20 %);
//  - a collapsing time step: below 1e-4 of the initial Courant step for 100 steps in a row.
// Each throws RunError saying what happened, when, where and which setting to change.
#include <cstddef>

#include "sphcast/case/case.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {

struct GuardLimits {
    double max_density_deviation = 0.5;
    double min_dt_ratio = 1e-4;          // of the initial Courant step cfl_factor * h / c0
    std::size_t collapse_steps = 100;    // consecutive steps below it
};

template <int D>
class RunGuard {
public:
    // The domain box is taken from the set-up particles (before any step); across: those of
    // every process (collective), in a distributed run whose set-up is on process 0. A resumed
    // run's comes from its checkpoint (archive).
    RunGuard(const Case& c, const Particles<D>& setup, const Distribution<D>* across = nullptr, GuardLimits limits = {});

    // Throws RunError if the state after the latest step is unhealthy.
    void check(const Simulation<D>& sim);

    // In a checkpoint: the box and the run of tiny steps, so that a resumed run (whose set-up
    // has no particles) is judged as the uninterrupted one.
    template <class A>
    void archive(A& a) {
        a(lo_);
        a(hi_);
        a(tiny_steps_);
    }

private:
    // i: the particle of group g at fault (none when g is null).
    [[noreturn]] void fail(const Simulation<D>& sim, const ParticleGroup* g, std::size_t i, const std::string& what,
                           const std::string& fix) const;
    void check_particles(const Simulation<D>& sim) const;
    void check_time_step(const Simulation<D>& sim);

    GuardLimits limits_;
    double min_dt_;
    Vec<D, double> lo_, hi_;
    std::size_t tiny_steps_ = 0;
};

}  // namespace sphcast
