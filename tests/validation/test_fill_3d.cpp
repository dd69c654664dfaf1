// 3D filling through the paper's inlet on CAD dies: a die the project does not ship, built
// with gmsh (tests/support/boss_die.hpp: a block with a round boss on top, so nothing is
// tuned to the two paper dies), fed through a rectangular gate at 5 m/s, and coarse runs of
// the paper's two dies (cases/die_model1_3d.yaml, die_model2_3d.yaml). For each: the
// injected volume follows velocity x gate area exactly, the mass balance is exact, no
// particle leaves the cavity, and the occupancy grid's fill fraction follows the injected
// volume until the die is nearly full: each sample within 10 % once the melt has left the
// thin jet or runners (a quarter to a half of the volume, per die), and its growth rate,
// fitted over the samples, within a bar of u A / V.
// At coarse spacings the occupancy cells along the free surface make the fill fraction run
// some per cent ahead of the injected volume late in the fill.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/run/fill_monitor.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"
#include "../support/boss_die.hpp"

namespace {

using namespace sphcast;
namespace fs = std::filesystem;

// Runs c, checks the fill fraction at six times up to `last_fraction` of the fill time
// (each within 10 % once `judged_from` of the volume is injected) and the invariants above;
// rate_bar bounds the fitted fill rate's relative error.
void expect_fills_at_the_inlet_flow_rate(const Case& c, double last_fraction, double judged_from, double rate_bar) {
    CaseSetup<3> s = build_case_setup<3>(c);
    ASSERT_TRUE(s.cavity && s.inlet);
    const Cavity<3> cavity = *s.cavity;
    const double volume = cavity.measure, flow = c.inlet.velocity * s.inlet->shape().gate_measure;
    FillMonitor<3> fill(c, cavity);
    Simulation<3> sim(solver_config_of(c), std::move(s.particles), s.domain, std::move(s.inlet));
    std::size_t leaked = 0;
    std::vector<double> times, fills;
    const double fill_time = volume / flow;
    for (int k = 1; k <= 6; ++k) {
        const double t_check = c.start_time + last_fraction * fill_time * k / 6;
        while (sim.time() < t_check * (1 - 1e-12)) sim.step(t_check);
        const auto& p = sim.particles();
        leaked += cavity.fluid_outside(p);
        fill.maybe_sample(sim.time(), p, true);
        const double expected = flow * sim.time() / volume;
        std::printf("%s t = %.4f s: fill %.3f, injected %.3f of the volume, %zu particles\n", c.name.c_str(), sim.time(),
                    fill.fill_fraction(), expected, p.size());
        if (expected > judged_from) {
            EXPECT_NEAR(fill.fill_fraction() / expected, 1.0, 0.10) << "at t = " << sim.time();
        }
        times.push_back(sim.time());
        fills.push_back(fill.fill_fraction());
    }
    double mt = 0, mf = 0, stt = 0, stf = 0;
    for (std::size_t k = 0; k < times.size(); ++k) { mt += times[k] / 6; mf += fills[k] / 6; }
    for (std::size_t k = 0; k < times.size(); ++k) { stt += (times[k] - mt) * (times[k] - mt); stf += (times[k] - mt) * (fills[k] - mf); }
    const double rate = stf / stt, expected_rate = flow / volume;
    std::printf("%s fill rate %.2f /s against u A / V = %.2f /s (%+.1f %%), %zu steps\n", c.name.c_str(), rate, expected_rate,
                100 * (rate / expected_rate - 1), sim.steps());
    EXPECT_NEAR(rate / expected_rate, 1.0, rate_bar);
    const Inlet<3>& in = *sim.inlet();
    EXPECT_NEAR((in.injected_volume() + in.travel() * in.shape().gate_measure) / (flow * sim.time()), 1.0, 1e-6);
    const ParticleGroup& fluid = sim.particles().fluid;
    const float* mass = fluid.scalar_data("mass");
    double inside = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) inside += mass[i];
    EXPECT_EQ(in.injected_mass(), inside);
    EXPECT_EQ(leaked, 0u);
}

// At 1.5 mm (6.7 particles across the block) the fitted rate is +8.5 % and every judged sample
// within 5 %. At 2 mm, five across, the free-surface cells made it +22.6 % with the lattice
// walls (the grid 14 % ahead of the injected volume from 72 % on) and +12.7 % with the old,
// three times denser walls; the finer run shows that this is the grid's resolution, not
// melt that is not there (the fluid's mean density stays within 1 % of rho0 in both).
TEST(Fill3D, DieBuiltInTheTestFillsAtTheInletFlowRate) {
    const fs::path die = test::boss_die_step();
    const Case c = read_case_text(R"(
name: boss_die
dimension: 3
particles: {spacing: 0.0015}
fluid: {density: 2380, viscosity: 1.3e-3, max_velocity: 6}
gravity: [0, 0, -9.81]
time: {end: 0.05, output_interval: 0.005}
numerics: {artificial_viscosity: {alpha: 0.2}}
geometry: {file: )" + die.string() + R"(}
inlet: {shape: rectangle, centre: [0, 0.010, 0.005], normal: [1, 0, 0], width_axis: [0, 1, 0], width: 0.008,
        height: 0.008, velocity: 5}
)", "boss_die.yaml");
    const double volume = (40 * 20 * 10 + M_PI * 36 * 8) * 1e-9;
    EXPECT_NEAR(build_case_setup<3>(c).cavity->measure, volume, 0.01 * volume);
    expect_fills_at_the_inlet_flow_rate(c, 0.86, 0.25, 0.15);
}

// The paper's dies at coarse spacings. While the melt is still in a runner a few cells
// across, the occupancy grid counts less than was injected, so each die's samples are judged
// from where it has left the runners.
Case paper_die(const std::string& name, double spacing, std::vector<std::string> sets = {}) {
    sets.push_back("particles.spacing=" + std::to_string(spacing));
    return read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/" + name + ".yaml", sets);
}

// Model 1 at 2.5 mm, 4 x 4 particles across its 10 mm runner: in the runner and fan gate
// the grid counts 14 % less than was injected (0.259 at 0.300); from 45 % on it agrees
// within 8 %.
TEST(Fill3D, PaperDieModel1FillsAtTheInletFlowRate) {
    expect_fills_at_the_inlet_flow_rate(paper_die("die_model1_3d", 0.0025), 0.9, 0.4, 0.10);
}

// Model 2 at 3 mm (12 898 wall particles, 1 567 fluid when full), its case's c0 = 300 m/s
// for the 20-30 m/s gate jets, with free-slip walls: with the wall set 3 times a lattice's
// (26 401, 17 walls per fluid particle) the no-slip passes made the run 5 times longer, and
// at 9 m/s the wall shear barely mattered: the two runs' fill fractions differed by at most
// 0.010 at every 5 ms output up to 40 ms (0.907 against 0.897). With the case's Courant factor
// of 0.3 the grid runs 8 % behind the injected volume while the melt climbs the sprue and
// crosses the runner (0.416 at 0.450) and 7 % behind in the cup (fitted rate -8.7 %).
TEST(Fill3D, PaperDieModel2FillsAtTheInletFlowRate) {
    expect_fills_at_the_inlet_flow_rate(paper_die("die_model2_3d", 0.003, {"walls.slip=free-slip"}), 0.9, 0.5, 0.10);
}

// die_model2's start on the modern preset at alpha = 0.02, at the shipped 1.5 mm: for its
// first 4 ms the melt rises up the straight sprue at the shot's 9 m/s. The inlet's outer
// particles leave it 0.7 dp from the wall particles of the faceted sprue and its rim, inside
// Eq. 9's reach (r0 = dp). With D at the case's max_velocity (30 m/s, chosen for c0: D = 900
// m^2/s^2) they were thrown at up to 94 m/s within four steps and the worst step's density
// deviation was 32.5 % (`walls.lj_speed: max_velocity`: still 84.9 m/s at 4 ms; the paper's
// scheme, damped by alpha = 0.2, 37.7 m/s at 0.25 ms and 112.8 m/s at 0.75 ms); with D at the
// gate velocity (81 m^2/s^2) the fastest particle stays near the gate jets' 30 m/s that the
// case names and the worst step is 6.12 % (fastest 33.9 m/s; on Wendland C2 at h = 2 dp 33.9 m/s
// and 5.65 %, with shifting at A = 2 35.2 m/s and 6.9 %; about 1 % at the outputs). 25 s on one thread.
TEST(Fill3D, DieModel2StartAtLowDissipationKeepsTheMeltTogether) {
    const Case c = read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/die_model2_3d.yaml",
                             {"numerics.scheme=modern", "numerics.artificial_viscosity.alpha=0.02"});
    CaseSetup<3> s = build_case_setup<3>(c);
    Simulation<3> sim(solver_config_of(c), std::move(s.particles), s.domain, std::move(s.inlet));
    double fastest = 0;
    while (sim.time() < 0.004 * (1 - 1e-12)) {
        sim.step(0.004);
        const VectorRef<3> v = vector_field<3>(sim.particles().fluid, "velocity");
        for (std::size_t i = 0; i < sim.particles().fluid.size(); ++i) fastest = std::max(fastest, double(norm(v[i])));
    }
    std::printf("first 4 ms: fastest particle %.1f m/s, density deviation %.2f %%, %zu particles\n", fastest,
                100 * sim.max_density_deviation(), sim.particles().fluid.size());
    EXPECT_LT(fastest, 1.5 * c.max_velocity);
    EXPECT_LT(sim.max_density_deviation(), 0.10);
}

}  // namespace
