#pragma once
// A domain decomposition as the step sees it: the hooks Simulation calls so that a run split
// over processes computes what one process would (distributed/decomposition.hpp implements
// them on Open MPI and Zoltan). The physics does not see it, except through the ghost
// refreshes between passes (neighbours/halo.hpp).
//
// Each process owns the melt and walls inside its part of space; ghost copies of the
// particles within a support of its part (field "halo" = 1) are appended before the sort
// and dropped after the step. The inlet set, a few rows, is on every process.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sphcast/core/particles.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/neighbours/halo.hpp"

namespace sphcast {

// What a gather brings: every field (names empty) or the named ones, and the walls or not.
struct GatherSelection {
    std::vector<std::string> names;
    bool walls = true;

    static GatherSelection everything() { return {}; }
};

template <int D>
class Distribution : public Halo {
public:
    // The fields the decomposition carries (the halo flag) on every group.
    virtual void declare_fields(Particles<D>& p) const = 0;
    // Once, before the first step (collective): process 0 set up the whole case and sends each
    // process its part, one at a time, or the processes hold particles anywhere (the parts of a
    // distributed checkpoint) and send each to its owner; then each takes the ghost copies of
    // the walls next to it (across periodic axes of the domain too).
    virtual void start(Particles<D>& p, real support, const Domain<D>& domain) = 0;
    // Before a step's sort: melt to the process that owns its place (after a rebalance, walls
    // too), and ghost copies of the neighbours' melt. Returns true when the walls changed.
    virtual bool exchange(Particles<D>& p, real support) = 0;
    // The box and count of a group over all processes (the cell lattice of the sort).
    virtual CellLattice<D> lattice(const ParticleGroup& g) const = 0;
    // The sort moved group g's particles: new index k holds old order[k].
    virtual void sorted(const ParticleGroup& g, const std::vector<std::uint32_t>& order) = 0;
    // After the step's drift: the ghosts go, and of the `spawned` melt particles the inlet
    // appended, each process keeps those in its part.
    virtual void finish_step(Particles<D>& p, std::size_t spawned) = 0;
    // Collective: every process's particles (ghosts left out) into `into` on process 0, for
    // the outputs that are those of a serial run; empty groups elsewhere. `only`: the melt and
    // walls with only those of their fields (and their ids) travel, as a picture needs them.
    // `into` keeps its columns' memory where its fields are the same as last time.
    virtual void gather(const Particles<D>& p, Particles<D>& into, const GatherSelection& only) const = 0;
    // Collective: load balance and communication figures (for summary.json).
    virtual std::vector<std::pair<std::string, double>> figures(const Particles<D>& p, double wall_seconds) const = 0;
    // The particles this process computes (the inlet set counted on process 0 only): summed
    // over the processes, a serial run's count.
    virtual std::size_t owned(const Particles<D>& p) const = 0;
    // Reductions over the processes.
    virtual double min(double v) const = 0;
    virtual double max(double v) const = 0;
    virtual double sum(double v) const = 0;
    // Collective: v summed element by element over the processes, on every process (exact:
    // integers add in any order).
    virtual void sum_in_place(std::vector<std::int64_t>& v) const = 0;
    // Collective: each element of v, the least over the processes, on every process.
    virtual void min_in_place(std::span<double> v) const = 0;
    // Collective: every process's values, one after the other in process order, on every
    // process (what a few particles tell a validation probe, without gathering them all).
    virtual std::vector<double> concatenated(std::span<const double> v) const = 0;
    // Collective: process `from`'s bytes on every process.
    virtual void broadcast(std::string& bytes, int from) const = 0;
};

// Collective: lo and hi, this process's box, become the box around every process's (exactly:
// one MIN over the low corners and the negated high ones). A process holding nothing passes
// lo = +max, hi = -max.
template <int D, class T>
void box_across(const Distribution<D>& d, Vec<D, T>& lo, Vec<D, T>& hi) {
    std::array<double, 2 * D> least;
    for (int a = 0; a < D; ++a) { least[a] = double(lo[a]); least[D + a] = -double(hi[a]); }
    d.min_in_place(least);
    for (int a = 0; a < D; ++a) { lo[a] = T(least[a]); hi[a] = T(-least[D + a]); }
}

}  // namespace sphcast
