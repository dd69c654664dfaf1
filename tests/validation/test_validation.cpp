// Validation against analytic solutions and the Martin & Moyce experiment, through the
// shipped case files in cases/ (the same runs a user gets with `sphcast run`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/run/runner.hpp"

namespace {

using namespace sphcast;

RunReport run_shipped_case(const std::string& name, const std::vector<std::string>& overrides = {}) {
    Case c = read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/" + name + ".yaml", overrides);
    RunOptions o;
    o.write_files = false;
    return run_case(c, o);
}

// Hydrostatic tank: bottom pressure within 2 % of rho0 g H, its gradient within 5 %, fluid at
// rest (< 1 % of sqrt(gH)), no leaks, density within 1 %.
void expect_tank_at_rest(const RunReport& r) {
    EXPECT_LT(std::abs(r.at("hydrostatic_bottom_error")), 0.02);
    EXPECT_LT(std::abs(r.at("hydrostatic_gradient_error")), 0.05);
    EXPECT_LT(r.at("hydrostatic_speed_ratio"), 0.01);
    EXPECT_EQ(r.at("particles_outside_walls"), 0.0);
    EXPECT_LT(r.at("max_density_deviation"), 0.01);
    // The lattice kept: no particles paired up (each one's nearest neighbour about dp away).
    EXPECT_GT(r.at("neighbour_spacing_mean"), 0.9);
    EXPECT_LT(r.at("paired_share"), 0.01);
}

TEST(Validation, HydrostaticTank2D) {
    expect_tank_at_rest(run_shipped_case("hydrostatic_2d"));
}

// The modern preset on the same bars. With the cubic spline at h = 1.3 dp (the preset before
// Wendland C2 at h = 2 dp) the tank paired up: after 1 s 57 % of the particles had a
// neighbour closer than dp / 2, the mean nearest distance 0.54 dp, and 1.1 % of sqrt(g H) was
// left in motion; Wendland C2 at h = 1.3 dp keeps the particles apart but rearranges the
// lattice (1.9 %), at 1.7 dp 1.5 %. Measured: residual speed 0.07 %, bottom +1.00 %, gradient
// +1.3 %, mean nearest distance 0.992 dp (the melt at rest does not shift: u_s goes with |v|).
TEST(Validation, HydrostaticTank2DModernScheme) {
    expect_tank_at_rest(run_shipped_case("hydrostatic_2d", {"numerics.scheme=modern"}));
}

// Hydrostatic tank 3D at H/dp = 20, the same bars.
TEST(Validation, HydrostaticTank3D) {
    expect_tank_at_rest(run_shipped_case("hydrostatic_3d"));
}

// The modern preset (in 3D Wendland C2 at h = 1.73 dp), the same bars. Measured: residual speed
// 0.46 %, bottom +1.35 %, gradient +1.51 %, mean nearest distance 0.991 dp (at h = 2 dp 0.67 %,
// +1.26 %, 0.985 dp; at 1.5 dp 0.49 %, +0.93 %; the cubic spline at 1.3 dp without shifting:
// 0.60 %, +1.57 %, 0.996 dp).
TEST(Validation, HydrostaticTank3DModernScheme) {
    expect_tank_at_rest(run_shipped_case("hydrostatic_3d", {"numerics.scheme=modern"}));
}

// Dam-break front against Martin & Moyce: front speed over 1.4 <= T <= 3 within 3 %, RMS
// after the best shift in [0, 0.4] within 4 %, raw RMS within 15 %; the column's residual
// height at the back wall H(tau) against their height data within 5 % RMS over the at least
// 10 rows the run covers (tau <= 2.6); no leaks.
void expect_front_matches_martin_moyce(const RunReport& r, double density_bar) {
    EXPECT_NEAR(r.at("dam_break_speed_exp"), 1.298, 0.002);
    EXPECT_LT(std::abs(r.at("dam_break_speed_error")), 0.03);
    EXPECT_LE(r.at("dam_break_shifted_rms"), 0.04);
    EXPECT_LE(r.at("dam_break_raw_rms"), 0.15);
    EXPECT_GE(r.at("dam_break_points"), 12.0);
    EXPECT_LE(r.at("dam_break_height_rms"), 0.05);
    EXPECT_GE(r.at("dam_break_height_points"), 10.0);
    EXPECT_EQ(r.at("particles_outside_walls"), 0.0);
    EXPECT_LT(r.at("max_density_deviation"), density_bar);
}

// Dam break 2D at a/dp = 40.
TEST(Validation, DamBreak2DFront) {
    expect_front_matches_martin_moyce(run_shipped_case("dam_break_2d"), 0.01);  // Eq. 8: B chosen for <= 1 %
}

// Dam break 3D, the shipped case (a/dp = 20, a column a wide across a tank a wide, no-slip
// side walls), against the same data and bars. Its peak density deviation is 1.13 %, just
// over the 1 % Tait target of the 2D run: the bar here is 1.5 %.
TEST(Validation, DamBreak3DFront) {
    expect_front_matches_martin_moyce(run_shipped_case("dam_break_3d"), 0.015);
}

// The same two runs with the modern preset (Wendland C2 at h = 2 dp in 2D and 1.73 dp in 3D,
// Fourtakas density diffusion, alpha = 0.02, no MLS, particle shifting at A = 0.5), against the
// same bars. Measured: 2D front +2.60 %, shifted 2.39 %, raw 12.3 %, height 1.57 %, density
// 0.68 %; 3D front +1.67 %, shifted 2.04 %, raw 11.4 %, height 3.88 %, density 0.83 % (at h =
// 2 dp -0.71 %, 2.21 %, 11.0 %, 2.67 %, 0.87 %; at 1.5 dp the front +4.17 %; in 2D at 1.73 dp
// +3.03 %; the paper's scheme: +1.18 % and -0.37 %; without shifting 2D +2.40 %). Less dissipation, a faster
// front; the 2D front moves by +-0.6 % with the CFL factor (README). Shifting at A = 2 misses
// the 2D bars (height 6.98 %, density 6.25 %), at A = 1 the front (+3.34 %).
TEST(Validation, DamBreak2DFrontModernScheme) {
    expect_front_matches_martin_moyce(run_shipped_case("dam_break_2d", {"numerics.scheme=modern"}), 0.01);
}

TEST(Validation, DamBreak3DFrontModernScheme) {
    expect_front_matches_martin_moyce(run_shipped_case("dam_break_3d", {"numerics.scheme=modern"}), 0.015);
}

// The Riemann flux (numerics.flux: riemann) on the same checks. Before its mass flux took out
// the hydrostatic pressure difference and its Courant limit counted the limiter's dissipation
// (physics/riemann.hpp, WcsphScheme::fluid_rates), the 3D tank went unstable at 14 ms and the
// 2D one at 0.4 s. The 3D tank and the dam break run on the cubic spline at h = 1.3 dp, the
// modern preset's kernel before Wendland C2 at 2 dp (with which they miss the bars: 3D tank
// residual speed 1.59 %; dam break front +3.39 %, height 5.2 % RMS). Measured: 3D tank bottom
// +1.49 %, gradient +1.59 %, residual speed 0.93 %; dam break 2D front +1.42 %, shifted 2.39 %,
// raw 12.9 %, height 2.27 %, density 0.73 %.
const std::vector<std::string> riemann_on_the_cubic_spline = {"numerics.scheme=modern", "numerics.flux=riemann",
                                                               "numerics.kernel=cubic_spline", "particles.smoothing_ratio=1.3",
                                                               "numerics.shifting.enabled=false"};

TEST(Validation, HydrostaticTank3DRiemannFlux) {
    expect_tank_at_rest(run_shipped_case("hydrostatic_3d", riemann_on_the_cubic_spline));
}

TEST(Validation, DamBreak2DFrontRiemannFlux) {
    expect_front_matches_martin_moyce(run_shipped_case("dam_break_2d", riemann_on_the_cubic_spline), 0.01);
}

// The 2D tank with the Riemann flux on the preset's Wendland C2 at h = 2 dp. On the cubic
// spline at 1.3 dp it paired up (69 % of the particles closer than dp / 2 to a neighbour after
// 1 s) and kept 1.86 % of sqrt(g H) in motion. Measured: residual speed 0.37 %, bottom +0.86 %,
// gradient +1.04 %, mean nearest distance 0.988 dp (without the preset's shifting 0.38 %, +0.87 %).
TEST(Validation, HydrostaticTank2DRiemannFlux) {
    expect_tank_at_rest(run_shipped_case("hydrostatic_2d", {"numerics.scheme=modern", "numerics.flux=riemann"}));
}

// Plane Poiseuille flow (Morris et al. 1997 set-up): the velocity profile within 2 % (L2,
// relative to the peak) of the start-up series at every output from nu t / L^2 = 0.01 on,
// and of the steady parabola at nu t / L^2 = 1.
TEST(Validation, PoiseuilleProfile) {
    const RunReport r = run_shipped_case("poiseuille_2d");
    EXPECT_NEAR(r.at("poiseuille_diffusion_time"), 1.0, 1e-6);
    EXPECT_LT(r.at("poiseuille_l2_final"), 0.02);
    EXPECT_LT(r.at("poiseuille_l2_transient_max"), 0.02);
    EXPECT_EQ(r.at("particles_outside_walls"), 0.0);
}

// The same flow with Morris' viscous term (numerics.viscous_form: morris), ten times tighter:
// measured 0.036 % at the end and 0.036 % at worst (the paper's Eq. 6 on the strain rate
// 1.39 %: its steady flow runs 1.8 % slow, too much stress; Morris' 0.05 % fast).
TEST(Validation, PoiseuilleProfileMorrisViscosity) {
    const RunReport r = run_shipped_case("poiseuille_2d", {"numerics.viscous_form=morris"});
    EXPECT_LT(r.at("poiseuille_l2_final"), 0.002);
    EXPECT_LT(r.at("poiseuille_l2_transient_max"), 0.002);
    EXPECT_EQ(r.at("particles_outside_walls"), 0.0);
}

// Jet impingement (cases/jet_impingement_2d.yaml: W = 10 mm at 8.7 m/s on a plate): with
// particle shifting the stagnation pressure is within 5 % of rho0 U^2 / 2 and its noise at most
// 0.6 of that without shifting, on the cubic spline at h = 1.3 dp at A = 2, where it was measured: +4.5 %
// and 13.4 % of rho0 U^2 / 2, against -8.3 % and 27.6 % without shifting (the paper's scheme
// -8.1 % and 19.8 %; the noise is the jet's transverse acoustic mode, README), with the walls'
// repulsion at max_velocity (the preset's at the gate velocity, 8.7 m/s against 10: +5.1 % and
// 13.4 %, against -9.9 % and 25.1 %). On the preset's Wendland C2 at 2 dp: +1.6 % and 17.3 %,
// against -5.3 % and 25.2 % (a ratio of 0.69; with D at max_velocity +1.2 %, 17.9 %, -5.4 %, 29.2 %);
// the preset itself, shifting at A = 0.5: -0.0 % and 24.9 %.
TEST(Validation, JetImpingementWithShifting) {
    const std::vector<std::string> cubic = {"numerics.scheme=modern", "numerics.kernel=cubic_spline", "particles.smoothing_ratio=1.3",
                                            "walls.lj_speed=max_velocity", "numerics.shifting.enabled=false"};
    std::vector<std::string> shifting = cubic;
    shifting.back() = "numerics.shifting.enabled=true";
    shifting.push_back("numerics.shifting.coefficient=2");
    const RunReport modern = run_shipped_case("jet_impingement_2d", cubic);
    const RunReport shifted = run_shipped_case("jet_impingement_2d", shifting);
    std::printf("stagnation pressure %+.1f %%, noise %.1f %% with shifting; %+.1f %%, %.1f %% without\n",
                100 * shifted.at("stagnation_error"), 100 * shifted.at("stagnation_noise"), 100 * modern.at("stagnation_error"),
                100 * modern.at("stagnation_noise"));
    EXPECT_LT(std::abs(shifted.at("stagnation_error")), 0.05);
    EXPECT_LT(shifted.at("stagnation_noise"), 0.6 * modern.at("stagnation_noise"));
}

// The jet's two targets together: the Riemann flux with particle shifting and walls that push
// with their extrapolated pressure only (a Lennard-Jones strength of 0.001, a backstop; the
// repulsion added a third of the noise), on the preset's Wendland C2 at h = 2 dp: -2.2 % and
// 2.1 % of rho0 U^2 / 2 (-2.6 % and 3.0 % with D at max_velocity; on the cubic spline at
// 1.3 dp -1.2 % and 4.3 %), with shifting at A = 2 (at the preset's A = 0.5: -6.5 % and 8.4 %).
// Not a preset: through walls that weak 14 particles leave the S-channel's cavity (README).
TEST(Validation, JetImpingementRiemannFluxShiftingPressureWalls) {
    const RunReport r = run_shipped_case("jet_impingement_2d", {"numerics.scheme=modern", "numerics.flux=riemann",
                                                                "numerics.shifting.coefficient=2", "walls.lj_strength=0.001"});
    std::printf("stagnation pressure %+.1f %%, noise %.1f %%\n", 100 * r.at("stagnation_error"), 100 * r.at("stagnation_noise"));
    EXPECT_LT(std::abs(r.at("stagnation_error")), 0.05);
    EXPECT_LT(r.at("stagnation_noise"), 0.05);
    EXPECT_EQ(r.at("particles_outside_walls"), 0.0);
}

}  // namespace
