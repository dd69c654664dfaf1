#pragma once
// One SPH run in memory: owns the particles and advances them step by step.
// Each step: sort into cells, predict (Eq. 11), MLS every N steps (Eqs. 16-20), the no-slip
// wall velocities (physics/no_slip.hpp), the two
// gather passes (Eqs. 5-9, 21), the time step (Eqs. 14-15), the leapfrog update (Eq. 12),
// then the inlet moves and spawns rows (Sec. 4.1.2) and outlets take out what left.
#include <cstddef>
#include <optional>

#include "sphcast/case/case.hpp"
#include "sphcast/inlet/inlet.hpp"
#include "sphcast/integrate/time_step.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/output/binary_stream.hpp"
#include "sphcast/particles/particle_set.hpp"
#include "sphcast/physics/rates.hpp"

namespace sphcast {

template <int D>
PhysicsModel<D> physics_model_of(const Case& c);

template <int D>
class Simulation {
public:
    Simulation(const Case& c, ParticleSet<D> particles, const Domain<D>& domain,
               std::optional<Inlet<D>> inlet = std::nullopt);

    // Advances by one time step, never past t_limit (so outputs land on their times).
    void step(double t_limit);

    double time() const { return time_; }
    double last_dt() const { return dt_prev_; }
    std::size_t steps() const { return steps_; }
    // Largest |rho/rho0 - 1| over fluid particles, at the last step and over the whole run.
    double density_deviation() const { return density_deviation_; }
    double max_density_deviation() const { return max_density_deviation_; }

    const ParticleSet<D>& particles() const { return p_; }
    ParticleSet<D>& particles() { return p_; }
    const PhysicsModel<D>& model() const { return model_; }
    const CellGrid<D>& grid() const { return grid_; }
    const std::optional<Inlet<D>>& inlet() const { return inlet_; }
    // Fluid that left through the outlets (geometry.outlets); per unit thickness in 2D.
    double outflow_mass() const { return outflow_mass_; }
    std::size_t outflow_particles() const { return outflow_particles_; }
    std::size_t bytes() { return p_.bytes() + grid_.bytes(); }

    // The whole state after a step (simulation/checkpoint.cpp): particles in their current
    // order, the clock, the density figures, the outflow and the inlet. Loading it into a
    // Simulation built from the same case continues bit for bit like the run that saved it.
    void save(BinaryWriter& out) const;
    void load(BinaryReader& in);

private:
    void reinitialise_density();
    void remove_outflow();
    double measure_density_deviation() const;

    Case case_;
    PhysicsModel<D> model_;
    Domain<D> domain_;
    TimeStepFactors factors_;
    CellGrid<D> grid_;
    ParticleSet<D> p_;
    std::optional<Inlet<D>> inlet_;
    double outflow_mass_ = 0;
    std::size_t outflow_particles_ = 0;
    std::vector<char> flagged_;  // scratch of remove_outflow
    std::vector<char> sees_fluid_;  // scratch of the no-slip wall pass
    double time_ = 0;
    double dt_prev_ = 0;
    std::size_t steps_ = 0;
    double density_deviation_ = 0;
    double max_density_deviation_ = 0;
};

}  // namespace sphcast
