#pragma once
// A scheme: the passes that sum a step's rates from the state at time t, and the fields their
// terms need. The paper's scheme is solver/wcsph_scheme.hpp; a new scheme is a new class here
// (its own list of passes), chosen once per run by make_scheme.
#include <limits>
#include <memory>
#include <vector>

#include "sphcast/core/particles.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/solver/config.hpp"

namespace sphcast {

// The neighbour search of every group, rebuilt by Simulation before the passes, and which of
// the static groups' cells have fluid within a support (walls far from the melt skip their
// passes).
template <int D>
struct Neighbours {
    CellGrid<D> fluid, inlet, wall;
    std::vector<char> wall_near_fluid, inlet_near_fluid;  // per cell of the wall / inlet grid
    const Halo* halo = nullptr;                           // a distributed run's ghost exchange
};

// Smallest time-step limits of the step (Eq. 14), before the safety factors of Eq. 15, and
// the largest density deviation |rho / rho0 - 1| of the melt at t.
struct StepLimits {
    double courant = std::numeric_limits<double>::infinity();
    double force = std::numeric_limits<double>::infinity();
    double density_deviation = 0;
};

template <int D>
class Scheme {
public:
    virtual ~Scheme() = default;
    // The fields the scheme's terms read and write, declared on each group.
    virtual void declare_fields(Particles<D>& p) const = 0;
    // All rates of the step from the state at t, in the scheme's passes; `step` counts the
    // steps before this one (the MLS filter runs every mls_interval steps).
    virtual StepLimits rates(Particles<D>& p, const Neighbours<D>& n, std::size_t step) = 0;
    virtual real support() const = 0;
};

template <int D>
std::unique_ptr<Scheme<D>> make_scheme(const SolverConfig& c);

}  // namespace sphcast
