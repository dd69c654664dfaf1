#include "sphcast/run/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sphcast/core/error.hpp"
#include "sphcast/integrate/leapfrog.hpp"
#include "sphcast/physics/mls.hpp"
#include "sphcast/physics/no_slip.hpp"
#include "sphcast/physics/wall_pressure.hpp"

namespace sphcast {

template <int D>
PhysicsModel<D> physics_model_of(const Case& c) {
    PhysicsModel<D> m;
    m.kernel = CubicSplineKernel<D>(real(c.h()));
    m.eos = TaitEquationOfState(real(c.density), real(c.c0()), real(c.gamma));
    m.viscosity = real(c.viscosity);
    m.artificial_viscosity = c.artificial_viscosity;
    m.av_alpha = real(c.av_alpha);
    m.av_beta = real(c.av_beta);
    m.xsph_epsilon = real(c.xsph_epsilon);
    m.no_slip = c.wall_slip == WallSlip::no_slip;
    m.wall_pressure = c.wall_pressure;
    m.lj = {real(c.lj_strength * c.max_velocity * c.max_velocity), real(c.lj_r0_ratio * c.spacing), c.lj_n1, c.lj_n2};
    for (int a = 0; a < D; ++a) m.gravity[a] = real(c.gravity[a]);
    return m;
}

template <int D>
Simulation<D>::Simulation(const Case& c, ParticleSet<D> particles, const Domain<D>& domain, std::optional<Inlet<D>> inlet)
    : case_(c), model_(physics_model_of<D>(c)), domain_(domain), p_(std::move(particles)), inlet_(std::move(inlet)),
      time_(c.start_time) {
    factors_ = {c.cfl_factor, c.force_factor, c.viscous_factor, c.max_dt};
    p_.for_each_field([](auto& field) { field.shrink_to_fit(); });
}

template <int D>
double Simulation<D>::measure_density_deviation() const {
    const std::ptrdiff_t n = std::ptrdiff_t(p_.size());
    const real rho0 = model_.eos.rho0;
    double dev = 0;
#pragma omp parallel for schedule(static) reduction(max : dev)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        if (is_fluid(p_.kind[i])) dev = std::max(dev, double(std::abs(p_.density[i] / rho0 - 1)));
    return dev;
}

// Eqs. 16-20: the MLS density replaces the predicted density at t; the half-step density is
// shifted by the same amount so the leapfrog goes on from the filtered field.
template <int D>
void Simulation<D>::reinitialise_density() {
    std::vector<real> filtered;
    mls_density_reinitialisation(p_, grid_, model_.kernel, filtered);
    for (std::size_t i = 0; i < p_.size(); ++i) {
        if (!is_fluid(p_.kind[i])) continue;
        p_.density_half[i] += filtered[i] - p_.density[i];
        p_.density[i] = filtered[i];
    }
}

// Fluid inside an outlet box has left the die: it is taken out and its mass counted.
template <int D>
void Simulation<D>::remove_outflow() {
    if (case_.outlets.empty()) return;
    flagged_.assign(p_.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        if (!is_fluid(p_.kind[i])) continue;
        for (const BoxSpec& box : case_.outlets) {
            bool in = true;
            for (int a = 0; a < D; ++a) in = in && p_.position[i][a] >= box.min[a] && p_.position[i][a] <= box.max[a];
            if (!in) continue;
            flagged_[i] = 1;
            outflow_mass_ += p_.mass[i];
            ++outflow_particles_;
            any = true;
            break;
        }
    }
    if (any) p_.erase_flagged(flagged_);
}

template <int D>
void Simulation<D>::step(double t_limit) {
    grid_.build(p_, model_.kernel.support(), domain_);
    leapfrog_predict(p_, dt_prev_);  // Eq. 11
    if (case_.mls && steps_ > 0 && steps_ % std::size_t(case_.mls_interval) == 0) reinitialise_density();
    density_deviation_ = measure_density_deviation();
    max_density_deviation_ = std::max(max_density_deviation_, density_deviation_);

    tait_pressures(p_, model_.eos);  // Eq. 8
    if (model_.wall_pressure) wall_pressures(p_, grid_, model_.kernel, model_.eos, model_.gravity);
    if (model_.no_slip) no_slip_wall_velocities(p_, grid_, model_.kernel, real(0.5) * model_.lj.r0, sees_fluid_);
    density_and_strain_rates(p_, grid_, model_, model_.no_slip ? &sees_fluid_ : nullptr);
    const StepLimits limits = accelerations(p_, grid_, model_);
    const double h = model_.kernel.h;
    // Before the first fluid enters, the sound speed still bounds the step (Eq. 14).
    const double courant = std::isfinite(limits.courant) ? limits.courant : h / case_.c0();
    double dt = combined_time_step(factors_, courant, limits.force,
                                   viscous_time_step(h, case_.kinematic_viscosity()));  // Eq. 15
    if (!(dt > 0) || !std::isfinite(dt)) {
        std::ostringstream msg;
        msg << "time step became " << dt << " at t = " << time_ << " s (step " << steps_
            << "): the run is unstable; try a smaller particles.spacing or numerics.time_step.cfl_factor";
        throw RunError(msg.str());
    }
    if (t_limit > time_) dt = std::min(dt, t_limit - time_);
    leapfrog_advance(p_, dt_prev_, dt);  // Eqs. 10, 12
    if (inlet_) inlet_->advance(p_, time_, dt);  // Sec. 4.1.2
    remove_outflow();
    time_ += dt;
    dt_prev_ = dt;
    ++steps_;
}

template PhysicsModel<2> physics_model_of<2>(const Case&);
template PhysicsModel<3> physics_model_of<3>(const Case&);
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sphcast
