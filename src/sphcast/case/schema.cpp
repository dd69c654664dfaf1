#include "sphcast/case/schema.hpp"

#include <charconv>
#include <cmath>

namespace sphcast {
namespace {

constexpr Bound above(double v) { return {v, false}; }
constexpr Bound at_least(double v) { return {v, true}; }
constexpr Bound at_most(double v) { return {v, true}; }

// Captureless, so it converts to the table's function pointer; list rows use `i`.
#define SPHCAST_FIELD(expr) [](Case& c, std::size_t i) -> CaseField { (void)i; return &(expr); }

std::vector<CaseKey> make_table() {
    using enum KeyType;
    const std::vector<std::string_view> axes{"x", "y", "z"};
    const std::vector<std::string_view> faces{"-x", "+x", "-y", "+y", "-z", "+z"};
    return {
        {.path = "name", .type = text, .default_yaml = "case",
         .doc = "Label for the run, used in output file names.",
         .field = SPHCAST_FIELD(c.name)},
        {.path = "dimension", .type = integer, .required = true, .min = at_least(2),
         .max = at_most(3), .example = "2",
         .doc = "2 or 3; every vector in the file has this many entries.",
         .field = SPHCAST_FIELD(c.dimension)},

        {.path = "particles.spacing", .type = number, .required = true, .min = above(0),
         .example = "0.01", .unit = "m", .doc = "Initial particle spacing dp.",
         .field = SPHCAST_FIELD(c.spacing)},
        {.path = "particles.smoothing_ratio", .type = number, .default_yaml = "1.3", .modern_default = "2",
         .modern_default_3d = "1.73", .min = at_least(1), .max = at_most(3),
         .doc = "Smoothing length over spacing, h/dp (Wendland C2 wants about 2 in 2D, where at 1.3 and 1.7 the tank at "
                "rest keeps moving; in 3D 1.73, about DualSPHysics' sqrt(3) dp, with a third fewer neighbours than at 2; "
                "at 1.5 the 3D dam-break front runs 4 % fast).",
         .field = SPHCAST_FIELD(c.smoothing_ratio)},

        {.path = "fluid.density", .type = number, .default_yaml = "1000", .min = above(0),
         .unit = "kg/m^3", .doc = "Rest density rho0.", .field = SPHCAST_FIELD(c.density)},
        {.path = "fluid.viscosity", .type = number, .default_yaml = "1.0e-3", .min = at_least(0),
         .unit = "Pa s", .doc = "Dynamic viscosity mu.", .field = SPHCAST_FIELD(c.viscosity)},
        {.path = "fluid.max_velocity", .type = number, .required = true, .min = above(0),
         .example = "2.0", .unit = "m/s",
         .doc = "Largest expected speed; sets c0 and the wall strength.",
         .field = SPHCAST_FIELD(c.max_velocity)},
        {.path = "fluid.sound_speed", .type = number, .default_yaml = "0", .min = at_least(0),
         .unit = "m/s", .doc = "Speed of sound c0; 0 means 10 * max_velocity.",
         .field = SPHCAST_FIELD(c.sound_speed)},
        {.path = "fluid.gamma", .type = number, .default_yaml = "7", .min = above(1),
         .doc = "Tait equation exponent.", .field = SPHCAST_FIELD(c.gamma)},

        {.path = "gravity", .type = vector, .default_yaml = "[0, -9.81]",
         .default_3d = "[0, 0, -9.81]", .unit = "m/s^2", .doc = "Body acceleration.",
         .field = SPHCAST_FIELD(c.gravity)},

        {.path = "time.start", .type = number, .default_yaml = "0", .unit = "s",
         .doc = "Simulated time at the first step.", .field = SPHCAST_FIELD(c.start_time)},
        {.path = "time.end", .type = number, .required = true, .example = "1.0", .unit = "s",
         .doc = "Simulated time to stop at; must exceed time.start.",
         .field = SPHCAST_FIELD(c.end_time)},
        {.path = "time.output_interval", .type = number, .required = true, .min = above(0),
         .example = "0.01", .unit = "s", .doc = "Simulated time between snapshots.",
         .field = SPHCAST_FIELD(c.output_interval)},
        {.path = "time.output_times", .type = number_list, .default_yaml = "[]", .unit = "s",
         .doc = "Extra snapshot times, each within [time.start, time.end].",
         .field = SPHCAST_FIELD(c.output_times)},

        // Resolved before every other key: its choice picks the other keys' defaults.
        {.path = "numerics.scheme", .type = choice, .default_yaml = "paper", .choices = {"paper", "modern"},
         .doc = "Preset of the numerics' defaults: the paper's scheme (He et al. 2011), or the modern one "
                "(Fourtakas density diffusion, artificial viscosity alpha = 0.02, no MLS, Wendland C2 at h = 2 dp, 1.73 dp in 3D, "
                "particle shifting with A = 0.5; the flux as given). "
                "Keys given in the case override it.",
         .field = SPHCAST_FIELD(c.scheme)},
        {.path = "numerics.kernel", .type = choice, .default_yaml = "cubic_spline", .modern_default = "wendland_c2",
         .choices = {"cubic_spline", "wendland_c2"},
         .doc = "Smoothing kernel: the paper's cubic spline (Eq. 4) or Wendland C2, which does not pair particles "
                "where little dissipation is left (Dehnen & Aly 2012).",
         .field = SPHCAST_FIELD(c.kernel)},
        {.path = "numerics.flux", .type = choice, .default_yaml = "paper", .choices = {"paper", "riemann"},
         .doc = "Pressure and mass exchange between fluid particles: the paper's Eqs. 5-7, or the low-dissipation "
                "Riemann solver of Zhang, Hu & Adams (2017), which replaces Eq. 6's pressure part, the artificial "
                "viscosity and the density diffusion between fluid particles.",
         .field = SPHCAST_FIELD(c.flux)},
        {.path = "numerics.viscous_form", .type = choice, .default_yaml = "strain_rate", .choices = {"strain_rate", "morris"},
         .doc = "The physical viscous term of the momentum equation: the paper's Eq. 6 on the shear strain rate "
                "(a second pass over the neighbours), or the laminar form of Morris, Fox & Zhu (1997), which "
                "reads the neighbours' velocities only and rides in the first pass.",
         .field = SPHCAST_FIELD(c.viscous_form)},
        {.path = "numerics.density_diffusion.type", .type = choice, .default_yaml = "none", .modern_default = "fourtakas",
         .choices = {"none", "molteni", "fourtakas"},
         .doc = "Density diffusion in the continuity equation: Molteni & Colagrossi (2009), or with "
                "the hydrostatic correction of Fourtakas et al. (2019).",
         .field = SPHCAST_FIELD(c.density_diffusion)},
        {.path = "numerics.density_diffusion.delta", .type = number, .default_yaml = "0.1",
         .min = at_least(0), .max = at_most(1), .doc = "Coefficient delta of the density diffusion.",
         .field = SPHCAST_FIELD(c.density_diffusion_delta)},
        {.path = "numerics.artificial_viscosity.enabled", .type = boolean, .default_yaml = "true",
         .doc = "Add Monaghan artificial viscosity.",
         .field = SPHCAST_FIELD(c.artificial_viscosity)},
        {.path = "numerics.artificial_viscosity.alpha", .type = number, .default_yaml = "0.1", .modern_default = "0.02",
         .min = at_least(0), .doc = "Linear coefficient alpha_Pi.",
         .field = SPHCAST_FIELD(c.av_alpha)},
        {.path = "numerics.artificial_viscosity.beta", .type = number, .default_yaml = "0",
         .min = at_least(0), .doc = "Quadratic coefficient beta_Pi.",
         .field = SPHCAST_FIELD(c.av_beta)},
        {.path = "numerics.xsph.epsilon", .type = number, .default_yaml = "0.3",
         .min = at_least(0), .max = at_most(1), .doc = "XSPH velocity smoothing; 0 disables.",
         .field = SPHCAST_FIELD(c.xsph_epsilon)},
        {.path = "numerics.mls.enabled", .type = boolean, .default_yaml = "true", .modern_default = "false",
         .doc = "Re-initialise density with the MLS filter.", .field = SPHCAST_FIELD(c.mls)},
        {.path = "numerics.mls.interval", .type = integer, .default_yaml = "30",
         .min = at_least(1), .doc = "Steps between MLS re-initialisations.",
         .field = SPHCAST_FIELD(c.mls_interval)},
        {.path = "numerics.shifting.enabled", .type = boolean, .default_yaml = "false", .modern_default = "true",
         .doc = "Particle shifting: the melt also drifts down its concentration gradient G at -A h U G, U its speed "
                "(Skillen et al. 2013, with the anti-clumping term of Sun et al. 2017), only along the "
                "free surface where it is within reach of one.",
         .field = SPHCAST_FIELD(c.shifting)},
        {.path = "numerics.shifting.coefficient", .type = number, .default_yaml = "2", .modern_default = "0.5",
         .min = above(0), .max = at_most(10),
         .doc = "A, the shifting's diffusion coefficient over h U dt (U the particle's speed; 2 is DualSPHysics'; "
                "at 1 and 2 the 2D dam break's front or its column height misses its bar on the modern preset).",
         .field = SPHCAST_FIELD(c.shifting_coefficient)},
        {.path = "numerics.shifting.anti_clumping", .type = number, .default_yaml = "0.2", .min = at_least(0),
         .max = at_most(1), .doc = "R, the weight of (W_ij / W(dp))^4 in the concentration gradient.",
         .field = SPHCAST_FIELD(c.shifting_anti_clumping)},
        {.path = "numerics.shifting.surface_threshold", .type = number, .default_yaml = "1.5", .default_3d = "2.4",
         .min = above(0), .max = at_most(3),
         .doc = "Divergence of position below which a melt particle is on the free surface (the dimension "
                "inside the melt, about 1.25 in 2D and 2.0 in 3D on a flat surface's row).",
         .field = SPHCAST_FIELD(c.shifting_surface_threshold)},
        {.path = "numerics.time_step.cfl_factor", .type = number, .default_yaml = "0.4",
         .min = above(0), .max = at_most(1), .doc = "Courant factor on h / c0.",
         .field = SPHCAST_FIELD(c.cfl_factor)},
        {.path = "numerics.time_step.force_factor", .type = number, .default_yaml = "0.25",
         .min = above(0), .max = at_most(1),
         .doc = "Factor on sqrt(h / a), a the largest acceleration.",
         .field = SPHCAST_FIELD(c.force_factor)},
        {.path = "numerics.time_step.viscous_factor", .type = number, .default_yaml = "0.125",
         .min = above(0), .max = at_most(1), .doc = "Factor on h^2 / nu.",
         .field = SPHCAST_FIELD(c.viscous_factor)},
        {.path = "numerics.time_step.max", .type = number, .default_yaml = "1.0",
         .min = above(0), .unit = "s", .doc = "Upper limit on the time step.",
         .field = SPHCAST_FIELD(c.max_dt)},

        // Choice order matches the WallSlip enumerators.
        {.path = "walls.slip", .type = choice, .default_yaml = "no-slip",
         .choices = {"no-slip", "free-slip"}, .doc = "Tangential condition at walls.",
         .field = SPHCAST_FIELD(c.wall_slip)},
        {.path = "walls.pressure", .type = boolean, .default_yaml = "true",
         .doc = "Walls carry the pressure extrapolated from the fluid (false: the paper's purely repulsive walls).",
         .field = SPHCAST_FIELD(c.wall_pressure)},
        {.path = "walls.lj_strength", .type = number, .default_yaml = "1.0", .min = above(0),
         .doc = "Repulsion D = lj_strength * v^2, v the speed that walls.lj_speed names.",
         .field = SPHCAST_FIELD(c.lj_strength)},
        {.path = "walls.lj_speed", .type = choice, .default_yaml = "max_velocity", .modern_default = "gate",
         .choices = {"max_velocity", "gate"},
         .doc = "The speed v of the repulsion D: fluid.max_velocity (the paper's), or gate: the shot's fastest gate velocity, the speed the melt meets the walls with (fluid.max_velocity where there is no inlet or its shot stands still).",
         .field = SPHCAST_FIELD(c.lj_speed)},
        {.path = "walls.lj_r0_ratio", .type = number, .default_yaml = "1.0", .min = above(0),
         .doc = "Repulsion cut-off r0 = lj_r0_ratio * dp. Below 0.71 (2D) or 0.87 (3D), half a diagonal of a lattice cell, a melt particle can rest among the wall particles out of their reach, and where two walls meet at a corner their particles leave wider holes (docs/validation.md, jet impingement).",
         .field = SPHCAST_FIELD(c.lj_r0_ratio)},
        {.path = "walls.lj_n1", .type = integer, .default_yaml = "12", .min = at_least(2),
         .doc = "Repulsive exponent; must exceed walls.lj_n2.", .field = SPHCAST_FIELD(c.lj_n1)},
        {.path = "walls.lj_n2", .type = integer, .default_yaml = "4", .min = at_least(1),
         .doc = "Attractive exponent.", .field = SPHCAST_FIELD(c.lj_n2)},
        {.path = "walls.layers", .type = integer, .default_yaml = "0", .min = at_least(0),
         .doc = "Wall particle layers; 0 fills the kernel support (and with a conducting die, thermal.enabled, "
                "reaches 3 sqrt(alpha_die (time.end - time.start)) deep).",
         .field = SPHCAST_FIELD(c.wall_layers)},

        {.path = "domain.periodic", .type = choice_list, .default_yaml = "[]", .choices = axes,
         .per_axis = true, .example = "[x]",
         .doc = "Periodic axes; needs domain.min and domain.max.",
         .field = SPHCAST_FIELD(c.periodic)},
        {.path = "domain.min", .type = vector, .default_yaml = "[0, 0]",
         .default_3d = "[0, 0, 0]", .example = "[0, 0]", .unit = "m",
         .doc = "Lower domain corner; required when domain.periodic is set.",
         .field = SPHCAST_FIELD(c.domain_min)},
        {.path = "domain.max", .type = vector, .default_yaml = "[0, 0]",
         .default_3d = "[0, 0, 0]", .example = "[1, 1]", .unit = "m",
         .doc = "Upper domain corner; as domain.min, and above it on periodic axes.",
         .field = SPHCAST_FIELD(c.domain_max)},

        {.path = "geometry.file", .type = path, .default_yaml = "\"\"",
         .doc = "Die drawing, relative to the case file: DXF in 2D; STEP, IGES, BREP or STL in 3D.",
         .field = SPHCAST_FIELD(c.geometry_file.file)},
        {.path = "geometry.scale", .type = number, .default_yaml = "0", .min = at_least(0),
         .doc = "Metres per drawing unit; 0 takes the unit from the file, else mm.",
         .field = SPHCAST_FIELD(c.geometry_file.scale)},
        {.path = "geometry.wall_layer", .type = text, .default_yaml = "WALL",
         .doc = "DXF layer of the die walls; \"*\" takes every layer but the inlet's.",
         .field = SPHCAST_FIELD(c.geometry_file.wall_layer)},
        {.path = "geometry.inlet_layer", .type = text, .default_yaml = "INLET",
         .doc = "DXF layer of the gate segment (inlet.shape: geometry).",
         .field = SPHCAST_FIELD(c.geometry_file.inlet_layer)},
        {.path = "geometry.thickness", .type = number, .default_yaml = "1", .min = above(0),
         .unit = "m", .doc = "2D: out-of-plane thickness for masses and flow rates.",
         .field = SPHCAST_FIELD(c.geometry_file.thickness)},
        {.path = "geometry.fluid_boxes", .type = item_list, .default_yaml = "[]",
         .example = "[{min: [0, 0], max: [0.5, 1]}]",
         .doc = "Blocks of fluid on the dp lattice anchored at min; needed unless an inlet feeds the run.",
         .field = SPHCAST_FIELD(c.fluid_boxes)},
        {.path = "geometry.fluid_boxes[].min", .type = vector, .required = true,
         .example = "[0, 0]", .unit = "m", .doc = "Lower corner.",
         .field = SPHCAST_FIELD(c.fluid_boxes[i].min)},
        {.path = "geometry.fluid_boxes[].max", .type = vector, .required = true,
         .example = "[0.5, 1]", .unit = "m", .doc = "Upper corner, above min on every axis.",
         .field = SPHCAST_FIELD(c.fluid_boxes[i].max)},
        {.path = "geometry.fluid_boxes[].velocity", .type = vector, .default_yaml = "[0, 0]",
         .default_3d = "[0, 0, 0]", .unit = "m/s", .doc = "Initial velocity.",
         .field = SPHCAST_FIELD(c.fluid_boxes[i].velocity)},
        {.path = "geometry.wall_boxes", .type = item_list, .default_yaml = "[]",
         .doc = "Hollow boxes whose faces are walls.", .field = SPHCAST_FIELD(c.wall_boxes)},
        {.path = "geometry.wall_boxes[].min", .type = vector, .required = true,
         .example = "[0, 0]", .unit = "m", .doc = "Lower corner of the inner surface.",
         .field = SPHCAST_FIELD(c.wall_boxes[i].min)},
        {.path = "geometry.wall_boxes[].max", .type = vector, .required = true,
         .example = "[1, 1]", .unit = "m", .doc = "Upper corner, above min on every axis.",
         .field = SPHCAST_FIELD(c.wall_boxes[i].max)},
        {.path = "geometry.wall_boxes[].open", .type = choice_list, .default_yaml = "[]",
         .choices = faces, .per_axis = true, .example = "[\"+y\"]",
         .doc = "Faces left out of the box.",
         .field = SPHCAST_FIELD(c.wall_boxes[i].open)},
        {.path = "geometry.wall_planes", .type = item_list, .default_yaml = "[]",
         .doc = "Finite flat walls.", .field = SPHCAST_FIELD(c.wall_planes)},
        {.path = "geometry.wall_planes[].axis", .type = choice, .required = true,
         .choices = axes, .per_axis = true, .example = "y", .doc = "Normal of the plane.",
         .field = SPHCAST_FIELD(c.wall_planes[i].axis)},
        {.path = "geometry.wall_planes[].position", .type = number, .required = true,
         .example = "0", .unit = "m", .doc = "Coordinate of the plane on its axis.",
         .field = SPHCAST_FIELD(c.wall_planes[i].position)},
        {.path = "geometry.wall_planes[].fluid_side", .type = sign, .required = true,
         .example = "1", .doc = "Side of the plane the fluid is on.",
         .field = SPHCAST_FIELD(c.wall_planes[i].fluid_side)},
        {.path = "geometry.wall_planes[].min", .type = vector, .required = true,
         .example = "[0, 0]", .unit = "m",
         .doc = "Lower end of the span; the axis entry is unused.",
         .field = SPHCAST_FIELD(c.wall_planes[i].min)},
        {.path = "geometry.wall_planes[].max", .type = vector, .required = true,
         .example = "[1, 0]", .unit = "m", .doc = "Upper end, above min off the axis.",
         .field = SPHCAST_FIELD(c.wall_planes[i].max)},

        {.path = "geometry.outlets", .type = item_list, .default_yaml = "[]",
         .doc = "Boxes that fluid leaves the run through (open ends, overflows, vents).",
         .field = SPHCAST_FIELD(c.outlets)},
        {.path = "geometry.outlets[].min", .type = vector, .required = true,
         .example = "[1, 0]", .unit = "m", .doc = "Lower corner.",
         .field = SPHCAST_FIELD(c.outlets[i].min)},
        {.path = "geometry.outlets[].max", .type = vector, .required = true,
         .example = "[1.1, 1]", .unit = "m", .doc = "Upper corner, above min on every axis.",
         .field = SPHCAST_FIELD(c.outlets[i].max)},

        {.path = "inlet.shape", .type = choice, .default_yaml = "none",
         .choices = {"none", "geometry", "segment", "rectangle", "circle"},
         .doc = "The paper's inlet: none; geometry (the DXF inlet layer); segment (2D); rectangle or circle (3D).",
         .field = SPHCAST_FIELD(c.inlet.shape)},
        {.path = "inlet.centre", .type = vector, .default_yaml = "[0, 0]", .default_3d = "[0, 0, 0]",
         .unit = "m", .doc = "Centre of the gate (segment, rectangle, circle).",
         .field = SPHCAST_FIELD(c.inlet.centre)},
        {.path = "inlet.normal", .type = vector, .default_yaml = "[0, 0]", .default_3d = "[0, 0, 0]",
         .example = "[1, 0]", .doc = "Direction into the cavity (segment, rectangle, circle).",
         .field = SPHCAST_FIELD(c.inlet.normal)},
        {.path = "inlet.width_axis", .type = vector, .default_yaml = "[0, 0]", .default_3d = "[0, 0, 0]",
         .doc = "Rectangle: direction of its width; zeros pick one.",
         .field = SPHCAST_FIELD(c.inlet.width_axis)},
        {.path = "inlet.width", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "m",
         .doc = "Segment length or rectangle width.", .field = SPHCAST_FIELD(c.inlet.width)},
        {.path = "inlet.height", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "m",
         .doc = "Rectangle height.", .field = SPHCAST_FIELD(c.inlet.height)},
        {.path = "inlet.radius", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "m",
         .doc = "Circle radius.", .field = SPHCAST_FIELD(c.inlet.radius)},
        {.path = "inlet.velocity", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "m/s",
         .doc = "Constant gate velocity; 0 uses inlet.profile.",
         .field = SPHCAST_FIELD(c.inlet.velocity)},
        {.path = "inlet.profile.time", .type = number_list, .default_yaml = "[]", .unit = "s",
         .doc = "Shot profile: increasing times of a piecewise-linear velocity table.",
         .field = SPHCAST_FIELD(c.inlet.profile_time)},
        {.path = "inlet.profile.velocity", .type = number_list, .default_yaml = "[]", .unit = "m/s",
         .doc = "Shot profile: the velocity at each time (gate, or plunger with inlet.plunger_area).",
         .field = SPHCAST_FIELD(c.inlet.profile_velocity)},
        {.path = "inlet.plunger_area", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "m^2",
         .doc = "> 0: the velocities are the plunger's; gate velocity = v * plunger_area / gate area.",
         .field = SPHCAST_FIELD(c.inlet.plunger_area)},

        {.path = "analysis.fill.enabled", .type = boolean, .default_yaml = "true",
         .doc = "Occupancy grid over the cavity (with a geometry file): fill fraction, fill time, voids.",
         .field = SPHCAST_FIELD(c.fill.enabled)},
        {.path = "analysis.fill.cell_ratio", .type = number, .default_yaml = "1", .min = at_least(0.25),
         .max = at_most(4), .doc = "Occupancy cell size over dp.",
         .field = SPHCAST_FIELD(c.fill.cell_ratio)},
        {.path = "analysis.fill.interval", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "s",
         .doc = "Simulated time between occupancy samples; 0: time.output_interval / 10.",
         .field = SPHCAST_FIELD(c.fill.interval)},
        {.path = "analysis.fill.stop_fraction", .type = number, .default_yaml = "0", .min = at_least(0),
         .max = at_most(1), .doc = "End the run once the cavity is this full; 0 runs to time.end.",
         .field = SPHCAST_FIELD(c.fill.stop_fraction)},

        {.path = "output.vtu", .type = boolean, .default_yaml = "true",
         .doc = "Write VTU snapshots.", .field = SPHCAST_FIELD(c.write_vtu)},
        {.path = "output.vtu_pieces", .type = boolean, .default_yaml = "true",
         .doc = "Under mpirun: each process writes its own particles as a piece (particles/particles_N_pK.vtu) and process 0 a .pvtu that lists them, which particles.pvd indexes, so no process holds every particle; false: process 0 gathers the particles into one .vtu, as one process writes it. No effect on one process.",
         .field = SPHCAST_FIELD(c.vtu_pieces)},
        {.path = "output.png", .type = boolean, .default_yaml = "true",
         .doc = "Write PNG pictures (2D cases with a geometry file).", .field = SPHCAST_FIELD(c.write_png)},
        {.path = "output.picture_field", .type = choice, .default_yaml = "pressure",
         .choices = {"pressure", "speed", "temperature"},
         .doc = "What colours the particles in the pictures (temperature: with thermal.enabled).",
         .field = SPHCAST_FIELD(c.picture_field)},
        {.path = "output.picture_width", .type = integer, .default_yaml = "1200", .min = at_least(200),
         .max = at_most(8000), .doc = "Picture width in pixels.", .field = SPHCAST_FIELD(c.picture_width)},
        {.path = "output.view_direction", .type = vector, .default_yaml = "[0, 0]", .default_3d = "[0, 0, -1]",
         .doc = "3D pictures: direction the camera looks along (orthographic).",
         .field = SPHCAST_FIELD(c.view_direction)},
        {.path = "output.view_up", .type = vector, .default_yaml = "[0, 1]", .default_3d = "[0, 1, 0]",
         .doc = "3D pictures: the direction shown upwards.", .field = SPHCAST_FIELD(c.view_up)},
        {.path = "output.sheet_times", .type = number_list, .default_yaml = "[]", .unit = "s",
         .doc = "Times of the panels of snapshots.png (up to 4); empty: time.output_times.",
         .field = SPHCAST_FIELD(c.sheet_times)},
        {.path = "output.probes", .type = item_list, .default_yaml = "[]",
         .doc = "Pressure sensors: the melt's pressure at each point every step, Shepard-interpolated from "
                "the fluid within a kernel support (empty where there is none), in probes.csv.",
         .field = SPHCAST_FIELD(c.probes)},
        {.path = "output.probes[].at", .type = vector, .required = true, .example = "[0.1, 0]", .unit = "m",
         .doc = "Where the sensor sits.", .field = SPHCAST_FIELD(c.probes[i].at)},
        {.path = "output.probes[].name", .type = text, .default_yaml = "\"\"",
         .doc = "Its column in probes.csv; empty: probe_<index>.", .field = SPHCAST_FIELD(c.probes[i].name)},
        {.path = "run.threads", .type = integer, .default_yaml = "0", .min = at_least(0),
         .doc = "Worker threads; 0 uses all cores.", .field = SPHCAST_FIELD(c.threads)},
        {.path = "run.rebalance_imbalance", .type = number, .default_yaml = "0.1", .min = at_least(0),
         .doc = "Under mpirun: the processes are repartitioned (Zoltan RCB) when the busiest one's typical step "
                "(the lower quartile of its steps' time outside MPI, looked at every 20 steps) takes more than "
                "(1 + this) times the mean.",
         .field = SPHCAST_FIELD(c.rebalance_imbalance)},
        {.path = "run.overlap_communication", .type = boolean, .default_yaml = "true",
         .doc = "Under mpirun: the ghost values a pass reads travel while it computes the particles more than a "
                "support inside the process's part; false waits for them before the pass (the results are the same).",
         .field = SPHCAST_FIELD(c.overlap_communication)},

        {.path = "thermal.enabled", .type = boolean, .default_yaml = "false",
         .doc = "Heat transfer and solidification: the melt carries its enthalpy and conducts (Cleary & Monaghan "
                "1999), the die conducts or is held behind an interface coefficient; the other thermal keys "
                "need this on.",
         .field = SPHCAST_FIELD(c.thermal.enabled)},
        {.path = "thermal.melt.liquidus", .type = number, .default_yaml = "595", .unit = "degC",
         .doc = "Liquidus: above it the melt is all liquid (A380: 595).", .field = SPHCAST_FIELD(c.thermal.liquidus)},
        {.path = "thermal.melt.solidus", .type = number, .default_yaml = "540", .unit = "degC",
         .doc = "Solidus, at most the liquidus; the liquid fraction is linear between them (A380: 540).",
         .field = SPHCAST_FIELD(c.thermal.solidus)},
        {.path = "thermal.melt.fraction_temperatures", .type = number_list, .default_yaml = "[]", .unit = "degC",
         .doc = "With thermal.melt.liquid_fractions, the liquid fraction as a table instead of linear: rising "
                "temperatures from the solidus to the liquidus (then give neither of those keys).",
         .field = SPHCAST_FIELD(c.thermal.fraction_temperatures)},
        {.path = "thermal.melt.liquid_fractions", .type = number_list, .default_yaml = "[]", .min = at_least(0),
         .max = at_most(1),
         .doc = "The liquid fraction at each of thermal.melt.fraction_temperatures: 0 at the first, 1 at the last, "
                "never falling; linear between.",
         .field = SPHCAST_FIELD(c.thermal.liquid_fractions)},
        {.path = "thermal.melt.latent_heat", .type = number, .default_yaml = "389e3", .min = at_least(0),
         .unit = "J/kg", .doc = "Latent heat of fusion, released between liquidus and solidus.",
         .field = SPHCAST_FIELD(c.thermal.latent_heat)},
        {.path = "thermal.melt.specific_heat", .type = number, .default_yaml = "1080", .min = above(0),
         .unit = "J/(kg K)", .doc = "Specific heat c_p of the melt, solid and liquid alike.",
         .field = SPHCAST_FIELD(c.thermal.specific_heat)},
        {.path = "thermal.melt.conductivity", .type = number, .default_yaml = "95", .min = above(0),
         .unit = "W/(m K)", .doc = "Thermal conductivity of the melt.", .field = SPHCAST_FIELD(c.thermal.conductivity)},
        {.path = "thermal.melt.pour_temperature", .type = number, .default_yaml = "680", .unit = "degC",
         .doc = "Temperature of the melt at the start and as the inlet delivers it.",
         .field = SPHCAST_FIELD(c.thermal.pour_temperature)},
        {.path = "thermal.melt.rigid_fraction", .type = number, .default_yaml = "0.5", .min = above(0),
         .max = at_most(1),
         .doc = "Solid fraction at which the melt stops flowing (Flemings' critical fraction) and is held at rest; "
                "below it the viscosity rises as fluid.viscosity (1 - f_s / this)^(-2.5 this) (Krieger & Dougherty "
                "1959), at most 1000 times.",
         .field = SPHCAST_FIELD(c.thermal.rigid_fraction)},
        {.path = "thermal.die.temperature", .type = number, .default_yaml = "200", .unit = "degC",
         .doc = "The die's initial temperature (held there with a heat_transfer_coefficient).",
         .field = SPHCAST_FIELD(c.thermal.die_temperature)},
        {.path = "thermal.die.density", .type = number, .default_yaml = "7800", .min = above(0), .unit = "kg/m^3",
         .doc = "Density of the conducting die (H13 steel: 7800).", .field = SPHCAST_FIELD(c.thermal.die_density)},
        {.path = "thermal.die.specific_heat", .type = number, .default_yaml = "460", .min = above(0),
         .unit = "J/(kg K)", .doc = "Specific heat of the conducting die.",
         .field = SPHCAST_FIELD(c.thermal.die_specific_heat)},
        {.path = "thermal.die.conductivity", .type = number, .default_yaml = "28", .min = above(0), .unit = "W/(m K)",
         .doc = "Thermal conductivity of the conducting die.", .field = SPHCAST_FIELD(c.thermal.die_conductivity)},
        {.path = "thermal.die.heat_transfer_coefficient", .type = number, .default_yaml = "0", .min = at_least(0),
         .unit = "W/(m^2 K)",
         .doc = "0: the die's wall particles conduct with the properties above. Above 0: the die is held at "
                "thermal.die.temperature and the melt loses h_c (T - T_die) per unit of contact area (then "
                "give no other die property).",
         .field = SPHCAST_FIELD(c.thermal.heat_transfer_coefficient)},

        {.path = "validation.type", .type = choice, .default_yaml = "none",
         .choices = {"none", "hydrostatic", "dam_break", "poiseuille", "stagnation"},
         .doc = "Reference solution to compare against; dam_break: the front against validation.data over "
                "T = t sqrt(2 g / a) from 1.4 to 3 (a run ending before T = 1.4 is refused); stagnation: the first of "
                "output.probes against the stagnation pressure rho0 U^2 / 2 of the inlet's jet, from validation.steady_from on.",
         .field = SPHCAST_FIELD(c.validation.type)},
        {.path = "validation.column_width", .type = number, .default_yaml = "0",
         .min = at_least(0), .unit = "m", .doc = "Dam break: initial column width a.",
         .field = SPHCAST_FIELD(c.validation.column_width)},
        {.path = "validation.column_height", .type = number, .default_yaml = "0",
         .min = at_least(0), .unit = "m", .doc = "Dam break or hydrostatic: column height.",
         .field = SPHCAST_FIELD(c.validation.column_height)},
        {.path = "validation.gap", .type = number, .default_yaml = "0", .min = at_least(0),
         .unit = "m", .doc = "Poiseuille: gap between the plates.",
         .field = SPHCAST_FIELD(c.validation.gap)},
        {.path = "validation.steady_from", .type = number, .default_yaml = "0", .min = at_least(0), .unit = "s",
         .doc = "Stagnation: the time from which the flow is steady and the probe is averaged.",
         .field = SPHCAST_FIELD(c.validation.steady_from)},
        {.path = "validation.data", .type = path, .default_yaml = "\"\"",
         .doc = "Reference CSV, relative to the case file; must exist if given.",
         .field = SPHCAST_FIELD(c.validation.data)},
        {.path = "validation.height_data", .type = path, .default_yaml = "\"\"",
         .doc = "Dam break: residual column height at the back wall (CSV tau,H; Martin & Moyce), compared too.",
         .field = SPHCAST_FIELD(c.validation.height_data)},
    };
}

#undef SPHCAST_FIELD

std::string type_name(const CaseKey& key) {
    switch (key.type) {
        case KeyType::text: return "string";
        case KeyType::path: return "path";
        case KeyType::choice: return "choice";
        case KeyType::boolean: return "bool";
        case KeyType::integer: return "integer";
        case KeyType::number: return "number";
        case KeyType::sign: return "integer";
        case KeyType::vector: return "vector";
        case KeyType::number_list: return "list of numbers";
        case KeyType::choice_list: return "list of choices";
        case KeyType::item_list: return "list of maps";
    }
    return "";
}

std::string quoted_list(const std::vector<std::string_view>& words) {
    std::string out;
    for (auto w : words) out += (out.empty() ? "`" : ", `") + std::string(w) + "`";
    return out;
}

std::string allowed_text(const CaseKey& key) {
    if (key.type == KeyType::sign) return "`1`, `-1`";
    if (!key.choices.empty())
        return quoted_list(key.choices) + (key.per_axis ? " (z only in 3D)" : "");
    return describe_range(key);
}

// "`a`", or "`a` (2D), `b` (3D)" where a 3D value differs.
std::string per_dimension_text(std::string_view value, std::string_view value_3d) {
    std::string out;
    out.append("`").append(value).append("`");
    if (!value_3d.empty()) out.append(" (2D), `").append(value_3d).append("` (3D)");
    return out;
}

std::string default_text(const CaseKey& key) {
    if (key.required) return "required";
    std::string out = per_dimension_text(key.default_yaml, key.default_3d);
    if (!key.modern_default.empty())
        out.append("; ").append(per_dimension_text(key.modern_default, key.modern_default_3d)).append(" with numerics.scheme: modern");
    return out;
}

// The 3D value where it is given and the run is 3D, else the value.
std::string_view in_dimension(std::string_view value, std::string_view value_3d, int dimension) {
    return dimension == 3 && !value_3d.empty() ? value_3d : value;
}

}  // namespace

const std::vector<CaseKey>& case_keys() {
    static const std::vector<CaseKey> table = make_table();
    return table;
}

const CaseKey* find_case_key(std::string_view path) {
    for (const auto& key : case_keys())
        if (key.path == path) return &key;
    return nullptr;
}

bool is_item_key(const CaseKey& key) { return key.path.find("[].") != std::string_view::npos; }

std::vector<const CaseKey*> item_keys(const CaseKey& list) {
    const std::string prefix = std::string(list.path) + "[].";
    std::vector<const CaseKey*> out;
    for (const auto& key : case_keys())
        if (key.path.starts_with(prefix)) out.push_back(&key);
    return out;
}

std::string_view leaf_name(std::string_view path) {
    const auto dot = path.rfind('.');
    return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

std::vector<std::string_view> allowed_choices(const CaseKey& key, int dimension) {
    if (!key.per_axis || dimension == 3) return key.choices;
    return {key.choices.begin(), key.choices.begin() + key.choices.size() * 2 / 3};
}

std::string_view default_for(const CaseKey& key, int dimension, std::string_view scheme) {
    if (scheme == "modern" && !key.modern_default.empty()) return in_dimension(key.modern_default, key.modern_default_3d, dimension);
    return in_dimension(key.default_yaml, key.default_3d, dimension);
}

std::string_view example_for(const CaseKey& key) {
    return key.example.empty() ? key.default_yaml : key.example;
}

std::string describe_range(const CaseKey& key) {
    const auto& lo = key.min;
    const auto& hi = key.max;
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string out;
    if (lo && hi) {
        out.append(lo->inclusive ? "[" : "(").append(format_number(lo->value)).append(", ");
        out.append(format_number(hi->value)).append(hi->inclusive ? "]" : ")");
    } else if (lo) {
        out.append(lo->inclusive ? ">= " : "> ").append(format_number(lo->value));
    } else if (hi) {
        out.append(hi->inclusive ? "<= " : "< ").append(format_number(hi->value));
    }
    return out;
}

bool in_range(const CaseKey& key, double value) {
    const bool lo_ok = !key.min || (key.min->inclusive ? value >= key.min->value
                                                       : value > key.min->value);
    const bool hi_ok = !key.max || (key.max->inclusive ? value <= key.max->value
                                                       : value < key.max->value);
    return lo_ok && hi_ok && !std::isnan(value);
}

bool key_ignored(const Case& c, std::string_view path) {
    if (!path.starts_with("thermal.") || path == "thermal.enabled") return false;
    if (!c.thermal.enabled) return true;
    if (!c.thermal.fraction_temperatures.empty() && (path == "thermal.melt.solidus" || path == "thermal.melt.liquidus"))
        return true;
    return c.thermal.heat_transfer_coefficient > 0 &&
           (path == "thermal.die.density" || path == "thermal.die.specific_heat" || path == "thermal.die.conductivity");
}

std::string format_number(double value) {
    std::array<char, 32> buf{};
    const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), value).ptr;
    return std::string(buf.data(), end);
}

std::string schema_markdown() {
    std::string out =
        "| Key | Type | Default | Allowed | Unit | Meaning |\n"
        "|---|---|---|---|---|---|\n";
    for (const auto& key : case_keys()) {
        out += "| `" + std::string(key.path) + "` | " + type_name(key) + " | " +
               default_text(key) + " | " + allowed_text(key) + " | " + std::string(key.unit) +
               " | " + std::string(key.doc) + " |\n";
    }
    return out;
}

}  // namespace sphcast
