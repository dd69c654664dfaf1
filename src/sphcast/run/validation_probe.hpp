#pragma once
// Validation probes: what a case compares itself against while it runs (validation.type).
// Each samples the particles after every step and reports its figures at the end; its samples
// travel in the checkpoint, so a validation run can be resumed.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sphcast/case/case.hpp"
#include "sphcast/core/archive.hpp"
#include "sphcast/core/exact_sum.hpp"
#include "sphcast/core/particles.hpp"
#include "sphcast/solver/distribution.hpp"

namespace sphcast {

// What a sample reads across the processes of a distributed run, each holding its own
// particles: a few reductions and short lists instead of every particle gathered on one
// process. On one process, its own values.
template <int D>
class AcrossProcesses {
public:
    explicit AcrossProcesses(const Distribution<D>* dist = nullptr) : dist_(dist) {}
    bool distributed() const { return dist_ != nullptr; }
    double max(double v) const { return dist_ ? dist_->max(v) : v; }
    double min(double v) const { return dist_ ? dist_->min(v) : v; }
    double sum(double v) const { return dist_ ? dist_->sum(v) : v; }
    // An exact sum over the processes: one process's sum of all the terms, bit for bit.
    double sum(const ExactSum& s) const {
        if (!dist_) return s.value();
        std::vector<std::int64_t> v(ExactSum::integers);
        s.write(v);
        dist_->sum_in_place(v);
        return ExactSum::read(v).value();
    }
    // Every process's values, in process order.
    std::vector<double> concatenated(std::vector<double> v) const {
        return dist_ ? dist_->concatenated(std::span<const double>(v)) : v;
    }

private:
    const Distribution<D>* dist_;
};

template <int D>
class ValidationProbe {
public:
    virtual ~ValidationProbe() = default;
    // Collective in a distributed run: every process samples its own particles, and every
    // process keeps the same samples.
    virtual void sample(double time, const Particles<D>& p, const AcrossProcesses<D>& across) = 0;
    // Collective too: p is this process's part, without ghosts.
    virtual void finish(double time, const Particles<D>& p, const AcrossProcesses<D>& across,
                        std::map<std::string, double>& figures) = 0;
    // Its samples in a checkpoint; each probe lists them once, in state().
    virtual void archive(Saver& a) = 0;
    virtual void archive(Loader& a) = 0;
};

// Implements both archive() directions of a probe from its template state(a).
template <int D, class Probe>
class ArchivedProbe : public ValidationProbe<D> {
public:
    void archive(Saver& a) override { static_cast<Probe*>(this)->state(a); }
    void archive(Loader& a) override { static_cast<Probe*>(this)->state(a); }
};

// nullptr for validation.type: none.
template <int D>
std::unique_ptr<ValidationProbe<D>> make_validation_probe(const Case& c);

// Fluid particles beyond a closed face of the first wall box (fluid above an open lid is
// not lost): zero for a watertight set-up.
template <int D>
std::size_t particles_outside_walls(const Case& c, const Particles<D>& p);

}  // namespace sphcast
