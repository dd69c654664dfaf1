#pragma once
// Validation probes: what a case compares itself against while it runs (validation.type).
// Each samples the particles after every step and reports its figures at the end; its samples
// travel in the checkpoint, so a validation run can be resumed.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sphcast/case/case.hpp"
#include "sphcast/core/archive.hpp"
#include "sphcast/core/particles.hpp"

namespace sphcast {

template <int D>
class ValidationProbe {
public:
    virtual ~ValidationProbe() = default;
    virtual void sample(double time, const Particles<D>& p) = 0;
    virtual void finish(double time, const Particles<D>& p, std::map<std::string, double>& figures) = 0;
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
