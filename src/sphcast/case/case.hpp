#pragma once
// A case: everything a run needs, in SI units, with defaults filled in.
// The defaults live in the schema table (case/schema.cpp), not here: this struct holds
// the resolved values that the reader writes.
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace sphcast {

struct BoxSpec {
    std::array<double, 3> min{};
    std::array<double, 3> max{};
    bool operator==(const BoxSpec&) const = default;
};

// A fluid block: particles on the lattice of spacing dp anchored at `min`.
struct FluidBoxSpec : BoxSpec {
    std::array<double, 3> velocity{};
    bool operator==(const FluidBoxSpec&) const = default;
};

// A hollow box whose faces are walls; faces named in `open` ("+y", "-x", ...) are left out.
struct WallBoxSpec : BoxSpec {
    std::vector<std::string> open;
    bool operator==(const WallBoxSpec&) const = default;
};

// A finite plane of wall particles perpendicular to `axis` at `position`, spanning
// [min, max] along the other axes; the fluid is on the side `fluid_side` (+1 or -1).
struct WallPlaneSpec : BoxSpec {
    int axis = 1;
    double position = 0;
    int fluid_side = 1;
    bool operator==(const WallPlaneSpec&) const = default;
};

enum class WallSlip { no_slip, free_slip };

// A die drawn in a CAD file: 2D outlines from DXF (walls on one layer, the gate on another).
struct GeometryFileSpec {
    std::string file;                 // empty: the box geometry of the case
    double scale = 0;                 // file units to metres; 0: from the file, else mm
    std::string wall_layer = "WALL";  // "*": every layer but the inlet's
    std::string inlet_layer = "INLET";
    double thickness = 1;             // 2D: out-of-plane thickness for masses and flow rates [m]
    bool operator==(const GeometryFileSpec&) const = default;
};

// The paper's inlet (Sec. 4.1.2) and the shot profile that drives it.
struct InletSpec {
    std::string shape = "none";  // none | geometry | segment | rectangle | circle
    std::array<double, 3> centre{};
    std::array<double, 3> normal{};      // into the cavity
    std::array<double, 3> width_axis{};  // rectangle: direction of the width
    double width = 0;
    double height = 0;
    double radius = 0;
    double velocity = 0;                    // constant gate velocity [m/s]
    std::vector<double> profile_time;       // or a piecewise-linear shot profile
    std::vector<double> profile_velocity;
    double plunger_area = 0;                // > 0: the velocities are the plunger's
    bool operator==(const InletSpec&) const = default;
    bool active() const { return shape != "none"; }
};

// Occupancy grid over the cavity: fill fraction, fill time, last-to-fill, trapped air.
struct FillSpec {
    bool enabled = true;
    double cell_ratio = 1.0;    // grid cell / dp
    double interval = 0;        // simulated time between samples; 0: output_interval / 10
    double stop_fraction = 0;   // end the run once this fill fraction is reached; 0: never
    bool operator==(const FillSpec&) const = default;
};

// A pressure sensor: the pressure of the melt at a point, written every step (probes.csv).
struct ProbeSpec {
    std::string name;            // the column's name; empty: probe_<index>
    std::array<double, 3> at{};  // where [m]
    bool operator==(const ProbeSpec&) const = default;
};

// What the run compares itself against; its figures go to summary.json.
struct ValidationSpec {
    std::string type = "none";  // none | hydrostatic | dam_break | poiseuille | stagnation
    double column_width = 0;    // dam break: a
    double column_height = 0;   // dam break: 2a; hydrostatic: H
    double gap = 0;             // poiseuille: plate gap L
    std::string data;           // dam break: front CSV (T,Z)
    std::string height_data;    // dam break: residual height CSV (tau,H); empty: not compared
    double steady_from = 0;     // stagnation: averaging from this time on
    bool operator==(const ValidationSpec&) const = default;
};

// Heat transfer and solidification: the melt's and the die's thermal properties [degC, SI].
// Defaults: an A380-type aluminium melt in an H13-type steel die (docs/case-format.md).
struct ThermalSpec {
    bool enabled = false;
    double liquidus = 595, solidus = 540;       // degC
    double latent_heat = 389e3;                 // J/kg
    double specific_heat = 1080;                // J/(kg K)
    double conductivity = 95;                   // W/(m K)
    double pour_temperature = 680;              // degC
    double rigid_fraction = 0.5;                // solid fraction at which the melt stops
    std::vector<double> fraction_temperatures;  // a table f_l(T): its temperatures, rising [degC]
    std::vector<double> liquid_fractions;       // and f_l there, 0 ... 1; empty: linear
    double die_temperature = 200;               // degC
    double die_density = 7800;                  // kg/m^3
    double die_specific_heat = 460;             // J/(kg K)
    double die_conductivity = 28;               // W/(m K)
    double heat_transfer_coefficient = 0;       // W/(m^2 K); > 0: the die held at its temperature
    bool operator==(const ThermalSpec&) const = default;
};

struct Case {
    std::string name = "case";
    std::string source_file;  // where it was read from (for messages)
    int dimension = 2;

    // particles
    double spacing = 0.0;          // dp [m]
    double smoothing_ratio = 1.3;  // h / dp

    // fluid
    double density = 1000.0;       // rho0 [kg/m^3]
    double viscosity = 1.0e-3;     // dynamic viscosity mu [Pa s]
    double max_velocity = 0.0;     // expected v_max [m/s]
    double sound_speed = 0.0;      // c0 [m/s]; 0 means 10 * max_velocity
    double gamma = 7.0;            // Tait exponent, Eq. 8

    std::array<double, 3> gravity{0.0, -9.81, 0.0};

    // time
    double start_time = 0.0;
    double end_time = 0.0;
    double output_interval = 0.0;
    std::vector<double> output_times;  // extra snapshot times

    // numerics
    std::string scheme = "paper";  // the preset of the numerics' defaults: paper | modern
    std::string kernel = "cubic_spline";         // cubic_spline | wendland_c2
    std::string flux = "paper";                  // paper | riemann
    std::string viscous_form = "strain_rate";    // strain_rate | morris
    std::string density_diffusion = "none";      // none | molteni | fourtakas
    double density_diffusion_delta = 0.1;
    bool artificial_viscosity = true;
    double av_alpha = 0.1;         // alpha_Pi, Eq. 7 (the schema default)
    double av_beta = 0.0;          // beta_Pi, Eq. 7
    double xsph_epsilon = 0.3;     // Eq. 21 (0 disables)
    bool mls = true;
    int mls_interval = 30;         // steps between MLS re-initialisations, Eqs. 16-20
    bool shifting = false;         // particle shifting (physics/particle_shifting.hpp)
    double shifting_coefficient = 2.0;
    double shifting_anti_clumping = 0.2;
    double shifting_surface_threshold = 1.5;  // 2.4 in 3D (the schema's default)
    double cfl_factor = 0.4;       // lambda1, Eq. 15
    double force_factor = 0.25;    // lambda2, Eq. 15
    double viscous_factor = 0.125; // dt <= factor * h^2 / nu
    double max_dt = 1.0;

    // walls
    WallSlip wall_slip = WallSlip::no_slip;
    bool wall_pressure = true;     // walls carry the fluid's extrapolated pressure
    double lj_strength = 1.0;      // D = lj_strength * v^2, Eq. 9
    std::string lj_speed = "max_velocity";  // v: max_velocity | gate (the fastest gate velocity)
    double lj_r0_ratio = 1.0;      // r0 / dp
    int lj_n1 = 12;
    int lj_n2 = 4;
    int wall_layers = 0;           // 0: enough layers to fill the kernel support

    // domain
    std::array<bool, 3> periodic{false, false, false};
    std::array<double, 3> domain_min{};
    std::array<double, 3> domain_max{};

    // geometry
    std::vector<FluidBoxSpec> fluid_boxes;
    std::vector<WallBoxSpec> wall_boxes;
    std::vector<WallPlaneSpec> wall_planes;
    std::vector<BoxSpec> outlets;  // fluid entering one leaves the run (overflows, vents, open ends)
    GeometryFileSpec geometry_file;
    InletSpec inlet;
    FillSpec fill;

    // output
    bool write_vtu = true;
    bool vtu_pieces = true;  // under mpirun: one piece per process and a .pvtu
    bool write_png = true;
    std::string picture_field = "pressure";  // pressure | speed
    int picture_width = 1200;
    std::vector<double> sheet_times;         // four-panel sheet; empty: time.output_times
    std::array<double, 3> view_direction{0, 0, -1};  // 3D pictures
    std::array<double, 3> view_up{0, 1, 0};
    std::vector<ProbeSpec> probes;
    int threads = 0;  // 0: OpenMP default
    double rebalance_imbalance = 0.1;  // on several processes: repartition above (1 + this) x the mean work
    bool overlap_communication = true;  // on several processes: passes compute their interior while ghost values travel

    ValidationSpec validation;
    ThermalSpec thermal;

    bool operator==(const Case&) const = default;  // e.g. a case_to_yaml round trip

    // Derived values.
    double h() const { return smoothing_ratio * spacing; }
    double c0() const { return sound_speed > 0 ? sound_speed : 10.0 * max_velocity; }
    double tait_b() const { return density * c0() * c0() / gamma; }  // B = rho0 c0^2 / gamma, Eq. 8
    double kinematic_viscosity() const { return viscosity / density; }
    double gravity_magnitude() const {
        return std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
    }
};

}  // namespace sphcast
