#include "sphcast/solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sphcast/core/error.hpp"
#include "sphcast/exec/parallel_for.hpp"
#include "sphcast/integrate/leapfrog.hpp"

namespace sphcast {

template <int D>
Particles<D> make_particles(const SolverConfig& c, const Models<D>& models) {
    Particles<D> p;
    make_scheme<D>(c)->declare_fields(p);
    for (const auto& m : models) m->declare_fields(p);
    return p;
}

template <int D>
Simulation<D>::Simulation(const SolverConfig& c, Particles<D> particles, const Domain<D>& domain, std::optional<Inlet<D>> inlet,
                          Models<D> models)
    : c_(c), scheme_(make_scheme<D>(c)), models_(std::move(models)), domain_(domain), p_(std::move(particles)),
      inlet_(std::move(inlet)), time_(c.start_time) {
    scheme_->declare_fields(p_);
    for (const auto& m : models_) m->declare_fields(p_);
    p_.for_each_group([](ParticleGroup& g) { g.shrink_to_fit(); });
    sort_walls();
}

// The walls are at rest: sorted into cells once, and their grid kept for the whole run.
template <int D>
void Simulation<D>::sort_walls() {
    nb_.wall.build(p_.wall, scheme_->support(), domain_);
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
void Simulation<D>::step(double t_limit) {
    const real support = scheme_->support();
    nb_.fluid.build(p_.fluid, support, domain_);  // Sec. 4.2
    nb_.inlet.build(p_.inlet, support, domain_);
    const VectorRef<D> fluid_x = vector_field<D>(p_.fluid, "position");
    nb_.wall_near_fluid = nb_.wall.cells_near(fluid_x, p_.fluid.size());
    nb_.inlet_near_fluid = nb_.inlet.cells_near(fluid_x, p_.fluid.size());

    const StepLimits limits = scheme_->rates(p_, nb_, steps_);
    for (const auto& m : models_) m->rates(p_, nb_, time_);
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
    if (t_limit > time_) dt = std::min(dt, t_limit - time_);
    p_.for_each_group([&](ParticleGroup& g) { leapfrog_advance<D>(g, dt_prev_, dt); });  // Eqs. 10-12, 21
    if (inlet_) inlet_->advance(p_, time_, dt);  // Sec. 4.1.2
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
