#include "sphcast/solver/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "sphcast/core/error.hpp"
#include "sphcast/exec/parallel_for.hpp"
#include "sphcast/integrate/leapfrog.hpp"
#include "sphcast/solver/heat_transfer.hpp"

namespace sphcast {

template <int D>
Particles<D> make_particles(const SolverConfig& c, const Models<D>& models) {
    Particles<D> p;
    make_scheme<D>(c)->declare_fields(p);
    for (const auto& m : physics_models<D>(c, models)) m->declare_fields(p);
    return p;
}

namespace {

// Eq. 9's D at the shot's fastest gate velocity, where the configuration asks for it and the
// run has an inlet that moves (a still one keeps D at max_velocity rather than no backstop).
template <int D>
SolverConfig with_gate_repulsion(SolverConfig c, const std::optional<Inlet<D>>& inlet) {
    const double v = inlet ? inlet->profile().max_gate_velocity() : 0.0;
    if (c.lj_gate_strength > 0 && v > 0) c.lj.strength = real(c.lj_gate_strength * v * v);
    return c;
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const SolverConfig& c, Particles<D> particles, const Domain<D>& domain, std::optional<Inlet<D>> inlet,
                          Models<D> models, std::unique_ptr<Distribution<D>> distribution)
    : c_(with_gate_repulsion(c, inlet)), scheme_(make_scheme<D>(c_)), models_(std::move(models)), domain_(domain), p_(std::move(particles)),
      inlet_(std::move(inlet)), dist_(std::move(distribution)), time_(c.start_time) {
    models_ = physics_models<D>(c_, std::move(models_));
    scheme_->declare_fields(p_);
    for (const auto& m : models_) m->declare_fields(p_);
    for (const auto& m : models_) m->initialise(p_);
    if (dist_) {
        dist_->declare_fields(p_);
        nb_.halo = dist_.get();
        // A set-up without particles (a resumed run's, whose checkpoint brings them) starts
        // at the first step, as a loaded state does.
        if (dist_->max(double(p_.fluid.size() + p_.wall.size())) > 0) dist_->start(p_, scheme_->support(), domain_);
        else loaded_ = true;
    }
    p_.for_each_group([](ParticleGroup& g) { g.shrink_to_fit(); });
    sort_walls();
}

// Sorts a group into its cells: on the lattice of the whole group in a distributed run, whose
// halo lists then follow the particles.
template <int D>
void Simulation<D>::sort(CellGrid<D>& grid, ParticleGroup& g) {
    if (!dist_) {
        grid.build(g, scheme_->support(), domain_);
        return;
    }
    const CellLattice<D> lattice = dist_->lattice(g);
    grid.build(g, scheme_->support(), domain_, &lattice, &order_);
    if (!order_.empty()) dist_->sorted(g, order_);
}

// The walls are at rest: sorted into cells once, and their grid kept for the whole run (in a
// distributed run, until a rebalance moves them).
template <int D>
void Simulation<D>::sort_walls() {
    sort(nb_.wall, p_.wall);
}

// Fluid inside an outlet box has left the die: it is taken out and its mass counted.
template <int D>
void Simulation<D>::remove_outflow() {
    if (c_.outlets.empty()) return;
    ParticleGroup& f = p_.fluid;
    const VectorRef<D> x = vector_field<D>(f, "position");
    const float* mass = f.scalar_data("mass");
    std::vector<char> flagged(f.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < f.size(); ++i) {
        for (const OutletBox& box : c_.outlets) {
            bool in = true;
            for (int a = 0; a < D; ++a) in = in && x.c[a][i] >= box.min[a] && x.c[a][i] <= box.max[a];
            if (!in) continue;
            flagged[i] = 1;
            outflow_mass_ += mass[i];
            ++outflow_particles_;
            any = true;
            break;
        }
    }
    if (any) f.erase_flagged(flagged);
}

template <int D>
void Simulation<D>::distribute() {
    if (loaded_) {
        loaded_ = false;
        if (dist_) {
            dist_->start(p_, scheme_->support(), domain_);
            p_.for_each_group([](ParticleGroup& g) { g.shrink_to_fit(); });  // process 0 may have held the whole set
        }
        sort_walls();
    }
    if (dist_ && dist_->exchange(p_, scheme_->support())) {
        p_.wall.shrink_to_fit();  // a rebalance moved walls between processes: static, they need no room to grow
        sort_walls();
    }
}

template <int D>
void Simulation<D>::step(double t_limit) {
    distribute();
    sort(nb_.fluid, p_.fluid);  // Sec. 4.2
    nb_.inlet.build(p_.inlet, scheme_->support(), domain_);  // on every process alike
    const VectorRef<D> fluid_x = vector_field<D>(p_.fluid, "position");
    nb_.wall_near_fluid = nb_.wall.cells_near(fluid_x, p_.fluid.size());
    nb_.inlet_near_fluid = nb_.inlet.cells_near(fluid_x, p_.fluid.size());

    for (const auto& m : models_) m->prepare(p_);
    StepLimits limits = scheme_->rates(p_, nb_, steps_);
    double model_limit = std::numeric_limits<double>::infinity();
    for (const auto& m : models_) model_limit = std::min(model_limit, m->rates(p_, nb_, time_, steps_));
    if (dist_) {  // one reduction: the smallest bounds on the step and the largest deviation (negated, exactly)
        std::array<double, 4> least{limits.courant, limits.force, model_limit, -limits.density_deviation};
        dist_->min_in_place(least);
        limits.courant = least[0];
        limits.force = least[1];
        model_limit = least[2];
        limits.density_deviation = -least[3];
    }
    density_deviation_ = limits.density_deviation;
    max_density_deviation_ = std::max(max_density_deviation_, density_deviation_);

    // Before the first fluid enters, the sound speed still bounds the step (Eq. 14).
    const double courant = std::isfinite(limits.courant) ? limits.courant : c_.h / c_.sound_speed;
    double dt = combined_time_step(c_.time_step, courant, limits.force, viscous_time_step(c_.h, c_.kinematic_viscosity()));  // Eq. 15
    if (!(dt > 0) || !std::isfinite(dt)) {
        std::ostringstream msg;
        msg << "time step became " << dt << " at t = " << time_ << " s (step " << steps_
            << "): the run is unstable; try a smaller particles.spacing or numerics.time_step.cfl_factor";
        throw RunError(msg.str());
    }
    dt = std::min(dt, model_limit);
    if (t_limit > time_) dt = std::min(dt, t_limit - time_);
    p_.for_each_group([&](ParticleGroup& g) { leapfrog_advance<D>(g, dt_prev_, dt); });  // Eqs. 10-12, 21
    const std::size_t spawned = inlet_ ? inlet_->advance(p_, time_, dt) : 0;  // Sec. 4.1.2
    if (dist_) dist_->finish_step(p_, spawned);
    remove_outflow();
    time_ += dt;
    dt_prev_ = dt;
    ++steps_;
}

template Particles<2> make_particles<2>(const SolverConfig&, const Models<2>&);
template Particles<3> make_particles<3>(const SolverConfig&, const Models<3>&);
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sphcast
