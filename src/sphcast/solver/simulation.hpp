#pragma once
// One SPH run in memory: owns the particles and advances them step by step.
//
// A step (step()):
//   sort the melt and the inlet set into cells           Sec. 4.2 (walls were sorted once)
//   the scheme's passes: every rate at time t             solver/wcsph_scheme.hpp
//   the models' passes (solver/model.hpp)
//   the time step from their limits                       Eqs. 14-15
//   leapfrog: kick, drift (with XSPH), predict            Eqs. 10-12, 21
//   the inlet moves and spawns rows                       Sec. 4.1.2
//   outlets take out the melt that left
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "sphcast/core/particles.hpp"
#include "sphcast/inlet/inlet.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/solver/config.hpp"
#include "sphcast/solver/distribution.hpp"
#include "sphcast/solver/model.hpp"
#include "sphcast/solver/scheme.hpp"

namespace sphcast {

// The groups of a run with every field its scheme (and its models) declare, and no particles yet.
template <int D>
Particles<D> make_particles(const SolverConfig& c, const Models<D>& models = {});

template <int D>
class Simulation {
public:
    // models: run after the scheme's passes every step; their fields are declared on the
    // particles here, zero where the set-up did not give them.
    // distribution: where given, this process runs its part of a decomposed run; process 0
    // passes the whole set-up and the others none (or each some: Distribution::start).
    Simulation(const SolverConfig& c, Particles<D> particles, const Domain<D>& domain,
               std::optional<Inlet<D>> inlet = std::nullopt, Models<D> models = {},
               std::unique_ptr<Distribution<D>> distribution = nullptr);

    // Advances by one time step, never past t_limit (so outputs land on their times).
    void step(double t_limit);

    // f(particles) with the melt's ghost copies of the other processes' particles within a
    // support of this process's part, at their current places (marked by halo_markers), for
    // figures that read neighbours across the parts' boundaries; the ghosts go again after.
    // Collective; in a serial run simply f(particles).
    template <class F>
    auto with_ghosts(F&& f) {
        distribute();
        struct Remove {
            Simulation& s;
            ~Remove() { if (s.dist_) s.dist_->finish_step(s.p_, 0); }
        } remove{*this};
        return f(std::as_const(p_));
    }

    double time() const { return time_; }
    double last_dt() const { return dt_prev_; }
    std::size_t steps() const { return steps_; }
    // Largest |rho/rho0 - 1| over fluid particles, at the last step and over the whole run.
    double density_deviation() const { return density_deviation_; }
    double max_density_deviation() const { return max_density_deviation_; }

    const Particles<D>& particles() const { return p_; }
    Particles<D>& particles() { return p_; }
    const SolverConfig& config() const { return c_; }
    const Neighbours<D>& neighbours() const { return nb_; }
    const std::optional<Inlet<D>>& inlet() const { return inlet_; }
    // Fluid that left through the outlets; per unit thickness in 2D.
    double outflow_mass() const { return outflow_mass_; }
    std::size_t outflow_particles() const { return outflow_particles_; }
    // The decomposition of a distributed run (null in a serial one).
    const Distribution<D>* distribution() const { return dist_.get(); }
    // Bytes held by the particle fields and the neighbour search.
    std::size_t bytes() const {
        return p_.bytes() + nb_.fluid.bytes() + nb_.inlet.bytes() + nb_.wall.bytes() + nb_.wall_near_fluid.capacity() +
               nb_.inlet_near_fluid.capacity();
    }

    // The whole state after a step: particles in their current order, the clock, the density
    // figures, the outflow and the inlet. Loading it into a Simulation built from the same case
    // continues bit for bit like the run that saved it. Without a.particles, all but this
    // process's part (archive_part): the rest of the state, alike on every process.
    template <class A>
    void archive(A& a) {
        if constexpr (A::loading) {
            p_.fluid.resize(0);
            p_.wall.resize(0);
            outflow_mass_ = 0;
            outflow_particles_ = 0;
        }
        if (a.particles) archive_part(a);
        a(p_.inlet);  // on every process
        a(p_.next_id);
        a(time_);
        a(dt_prev_);
        a(steps_);
        a(density_deviation_);
        a(max_density_deviation_);
        std::uint8_t has_inlet = inlet_.has_value();
        a(has_inlet);
        if constexpr (A::loading)
            if (bool(has_inlet) != inlet_.has_value()) a.fail("the saved run and this case differ in having an inlet");
        if (inlet_) a(*inlet_);
        if constexpr (A::loading) loaded();
    }

    // This process's part of the state: its melt and walls (ghost copies left out) and the
    // outflow it counted. Loading appends, so that a process may read several parts (a
    // checkpoint written on more processes), and the outflow adds up.
    template <class A>
    void archive_part(A& a) {
        p_.fluid.archive_part(a, halo_markers(p_.fluid));
        p_.wall.archive_part(a, halo_markers(p_.wall));
        double outflow_mass = outflow_mass_;
        std::uint64_t outflow_particles = outflow_particles_;
        a(outflow_mass);
        a(outflow_particles);
        if constexpr (A::loading) {
            outflow_mass_ += outflow_mass;
            outflow_particles_ += std::size_t(outflow_particles);
            loaded();
        }
    }

private:
    // After a load the walls' grid waits for the next step, and in a distributed run the
    // decomposition's start, which all processes reach together (a loading process may not
    // have the others' parts yet); parts loaded one after another are sorted once.
    void loaded() { loaded_ = true; }
    // Every melt particle on the process that owns its place, with the ghost copies of the
    // neighbours' melt: the start of a step (collective).
    void distribute();
    void sort(CellGrid<D>& grid, ParticleGroup& g);
    void sort_walls();
    void remove_outflow();

    SolverConfig c_;
    std::unique_ptr<Scheme<D>> scheme_;
    Models<D> models_;
    Domain<D> domain_;
    Particles<D> p_;
    Neighbours<D> nb_;
    std::optional<Inlet<D>> inlet_;
    bool loaded_ = false;  // a loaded state awaits the walls' sort (and the decomposition's start)
    std::unique_ptr<Distribution<D>> dist_;
    std::vector<std::uint32_t> order_;  // the last sort's permutation, for the decomposition
    double outflow_mass_ = 0;
    std::size_t outflow_particles_ = 0;
    double time_ = 0;
    double dt_prev_ = 0;
    std::size_t steps_ = 0;
    double density_deviation_ = 0;
    double max_density_deviation_ = 0;
};

}  // namespace sphcast
