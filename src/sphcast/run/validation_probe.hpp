#pragma once
// Validation probes: what a case compares itself against while it runs (validation.type).
// Each samples the particles after every step and reports its figures at the end; its samples
// travel in the checkpoint, so a validation run can be resumed.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sphcast/case/case.hpp"
#include "sphcast/output/binary_stream.hpp"
#include "sphcast/particles/particle_set.hpp"

namespace sphcast {

template <int D>
class ValidationProbe {
public:
    virtual ~ValidationProbe() = default;
    virtual void sample(double time, const ParticleSet<D>& p) = 0;
    virtual void finish(double time, const ParticleSet<D>& p, std::map<std::string, double>& figures) = 0;
    virtual void save(BinaryWriter& out) const = 0;
    virtual void load(BinaryReader& in) = 0;
};

// nullptr for validation.type: none.
template <int D>
std::unique_ptr<ValidationProbe<D>> make_validation_probe(const Case& c);

// Fluid particles beyond a closed face of the first wall box (fluid above an open lid is
// not lost): zero for a watertight set-up.
template <int D>
std::size_t particles_outside_walls(const Case& c, const ParticleSet<D>& p);

}  // namespace sphcast
