#include "sphcast/setup/solver_config.hpp"

namespace sphcast {

SolverConfig solver_config_of(const Case& c) {
    SolverConfig s;
    s.kernel = c.kernel == "wendland_c2" ? KernelChoice::wendland_c2 : KernelChoice::cubic_spline;
    s.density_diffusion = c.density_diffusion == "molteni"     ? DensityDiffusionChoice::molteni
                          : c.density_diffusion == "fourtakas" ? DensityDiffusionChoice::fourtakas
                                                               : DensityDiffusionChoice::none;
    s.density_diffusion_delta = c.density_diffusion_delta;
    s.flux = c.flux == "riemann" ? FluxChoice::riemann : FluxChoice::paper;
    s.spacing = c.spacing;
    s.h = double(real(c.h()));
    s.rest_density = c.density;
    s.sound_speed = c.c0();
    s.gamma = c.gamma;
    s.viscosity = c.viscosity;
    s.viscous_form = c.viscous_form == "morris" ? ViscousForm::morris : ViscousForm::strain_rate;
    s.artificial_viscosity = c.artificial_viscosity;
    s.av_alpha = c.av_alpha;
    s.av_beta = c.av_beta;
    s.xsph_epsilon = c.xsph_epsilon;
    s.mls = c.mls;
    s.mls_interval = c.mls_interval;
    s.shifting = {c.shifting, c.shifting_coefficient, c.shifting_anti_clumping, c.shifting_surface_threshold};
    s.no_slip = c.wall_slip == WallSlip::no_slip;
    s.wall_pressure = c.wall_pressure;
    s.lj = {real(c.lj_strength * c.max_velocity * c.max_velocity), real(c.lj_r0_ratio * c.spacing), c.lj_n1, c.lj_n2};
    if (c.lj_speed == "gate") s.lj_gate_strength = c.lj_strength;
    s.gravity = c.gravity;
    s.time_step = {c.cfl_factor, c.force_factor, c.viscous_factor, c.max_dt};
    for (const BoxSpec& b : c.outlets) s.outlets.push_back({b.min, b.max});
    s.start_time = c.start_time;
    const ThermalSpec& t = c.thermal;
    s.thermal = {.enabled = t.enabled,
                 .melt = {t.specific_heat, t.solidus, t.liquidus, t.latent_heat},
                 .melt_conductivity = t.conductivity,
                 .pour_temperature = t.pour_temperature,
                 .die_temperature = t.die_temperature,
                 .die_density = t.die_density,
                 .die_specific_heat = t.die_specific_heat,
                 .die_conductivity = t.die_conductivity,
                 .heat_transfer_coefficient = t.heat_transfer_coefficient,
                 .rigid_fraction = t.rigid_fraction};
    for (std::size_t k = 0; k < t.fraction_temperatures.size(); ++k)
        s.thermal.melt.liquid_fraction_table.push_back({t.fraction_temperatures[k], t.liquid_fractions[k]});
    return s;
}

}  // namespace sphcast
