#pragma once
// What the solver needs to know of a case, in the solver's own terms: filled once from the
// case file by the set-up layer (setup/solver_config.cpp), so the solver core depends on
// nothing but the standard library and OpenMP.
#include <array>
#include <cstddef>
#include <vector>

#include "sphcast/integrate/time_step.hpp"
#include "sphcast/physics/enthalpy.hpp"
#include "sphcast/physics/lennard_jones.hpp"

namespace sphcast {

enum class KernelChoice { cubic_spline, wendland_c2 };

// Density diffusion in the continuity equation (physics/density_diffusion.hpp).
enum class DensityDiffusionChoice { none, molteni, fourtakas };

// How the melt's particles exchange pressure and mass: the paper's Eqs. 5-7, or the Riemann
// solver of Zhang, Hu & Adams 2017 (physics/riemann.hpp), which replaces the pressure part of
// Eq. 6, the artificial viscosity and the density diffusion between fluid particles.
enum class FluxChoice { paper, riemann };

// The physical viscous term: the paper's Eq. 6 on the strain rate (physics/momentum.hpp), a
// pass of its own, or the laminar form of Morris, Fox & Zhu 1997 (physics/laminar_viscosity.hpp)
// in the melt's first pass.
enum class ViscousForm { strain_rate, morris };

// Particle shifting (physics/particle_shifting.hpp).
struct ShiftingConfig {
    bool enabled = false;
    double coefficient = 2;           // A in u_s = -A h |v| G
    double anti_clumping = 0.2;       // R
    double surface_threshold = 1.5;   // div r below which a particle is on the free surface
};

struct OutletBox {
    std::array<double, 3> min{}, max{};
};

// Heat transfer and solidification (solver/heat_transfer.hpp): the melt's and the die's
// properties. Temperatures in the case's unit (degC or K, alike throughout).
struct ThermalConfig {
    bool enabled = false;
    PhaseChange melt;                  // c_p, solidus, liquidus, latent heat
    double melt_conductivity = 0;      // [W/(m K)]
    double pour_temperature = 0;       // the melt at the start and from the inlet
    double die_temperature = 0;        // the die at the start (held there with an interface coefficient)
    double die_density = 0;            // [kg/m^3]
    double die_specific_heat = 0;      // [J/(kg K)]
    double die_conductivity = 0;       // [W/(m K)]
    double heat_transfer_coefficient = 0;  // h_c [W/(m^2 K)]; > 0: the die is held, not conducting
    double rigid_fraction = 0.5;       // solid fraction past which the melt is held (physics/mushy_viscosity.hpp)
    bool conducting_die() const { return heat_transfer_coefficient <= 0; }
};

struct SolverConfig {
    KernelChoice kernel = KernelChoice::cubic_spline;
    double spacing = 0;            // dp [m]
    double h = 0;                  // smoothing length [m]
    double rest_density = 1000;    // rho0, Eq. 8
    double sound_speed = 10;       // c0, Eq. 8
    double gamma = 7;              // Tait exponent, Eq. 8
    double viscosity = 0;          // dynamic mu [Pa s], Eq. 6
    ViscousForm viscous_form = ViscousForm::strain_rate;
    bool artificial_viscosity = true;
    double av_alpha = 0.1, av_beta = 0;   // Eq. 7
    double xsph_epsilon = 0.3;     // Eq. 21 (0: off)
    FluxChoice flux = FluxChoice::paper;
    DensityDiffusionChoice density_diffusion = DensityDiffusionChoice::none;
    double density_diffusion_delta = 0.1;
    bool mls = true;               // Eqs. 16-20 every mls_interval steps
    int mls_interval = 30;
    ShiftingConfig shifting;
    bool no_slip = true;           // walls extrapolate the fluid velocity (physics/no_slip.hpp)
    bool wall_pressure = true;     // walls carry the fluid's extrapolated pressure
    LennardJonesWall lj;           // Eq. 9
    // > 0: Eq. 9's D is this times the square of the inlet's fastest gate velocity instead
    // (Simulation resolves it from its inlet's shot profile; without an inlet lj stays).
    double lj_gate_strength = 0;
    std::array<double, 3> gravity{0, -9.81, 0};
    TimeStepFactors time_step;     // Eq. 15
    std::vector<OutletBox> outlets;  // fluid entering one leaves the run
    double start_time = 0;
    ThermalConfig thermal;

    double kinematic_viscosity() const { return viscosity / rest_density; }
};

}  // namespace sphcast
