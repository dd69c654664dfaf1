#pragma once
// A model beside the scheme: its own fields and its own pass over the particles, run after the
// scheme's passes in every step (a tracer, a passive scalar, a diagnostic). The fields it
// declares are integrated by the leapfrog, sorted, written and checkpointed like the
// scheme's, with no change anywhere else.
#include <limits>
#include <memory>
#include <vector>

#include "sphcast/core/particles.hpp"
#include "sphcast/solver/scheme.hpp"

namespace sphcast {

template <int D>
class Model {
public:
    virtual ~Model() = default;
    // The fields the model's terms read and write, declared on each group.
    virtual void declare_fields(Particles<D>& p) const = 0;
    // Its fields' values at the start of a run (a checkpoint's, when resuming, replace them).
    virtual void initialise(Particles<D>&) {}
    // Its derived fields at time t, before the scheme's passes, which may read them (a
    // temperature-dependent viscosity).
    virtual void prepare(Particles<D>&) {}
    // Its rates at time t, after the scheme's passes have summed theirs (the state, the
    // pressures and the neighbour search are those of time t); `step` counts the steps before
    // this one. Returns the largest time step its terms allow.
    virtual double rates(Particles<D>& p, const Neighbours<D>& n, double time, std::size_t step) = 0;
};

template <int D>
using Models = std::vector<std::shared_ptr<Model<D>>>;

}  // namespace sphcast
