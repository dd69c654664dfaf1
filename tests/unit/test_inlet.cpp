// The paper's inlet (Sec. 4.1.2): gate shapes, shot profiles, row spawning from the inlet
// group into the fluid group, and a straight channel fed through it (flow rate, plug profile,
// row spacing, mass accounting).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sphcast/case/reader.hpp"
#include "sphcast/inlet/inlet.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/inlet_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace {

using namespace sphcast;

TEST(ShotProfile, ConstantAndTableDisplacementIsExact) {
    const ShotProfile c = ShotProfile::constant(8.7);
    EXPECT_DOUBLE_EQ(c.gate_velocity(0.3), 8.7);
    EXPECT_NEAR(c.displacement(0.01, 0.03), 8.7 * 0.02, 1e-15);
    // Slow shot 0.5 m/s to t = 0.1 s, ramp to 5 m/s by 0.12 s, then fast.
    const ShotProfile t = ShotProfile::table({0.0, 0.1, 0.12}, {0.5, 0.5, 5.0});
    EXPECT_DOUBLE_EQ(t.gate_velocity(0.05), 0.5);
    EXPECT_NEAR(t.gate_velocity(0.11), 2.75, 1e-12);
    EXPECT_DOUBLE_EQ(t.gate_velocity(1.0), 5.0);
    EXPECT_NEAR(t.displacement(0.0, 0.1), 0.05, 1e-15);
    EXPECT_NEAR(t.displacement(0.1, 0.12), 0.5 * (0.5 + 5.0) * 0.02, 1e-15);
    EXPECT_NEAR(t.displacement(0.05, 0.2), 0.025 + 0.055 + 5.0 * 0.08, 1e-14);
    // Plunger 2 m/s over an area four times the gate's: 8 m/s at the gate.
    EXPECT_DOUBLE_EQ(ShotProfile::table({0.0}, {2.0}, 4.0).gate_velocity(0.0), 8.0);
}

TEST(InletShape, SharesCoverTheGateExactly) {
    const InletShape<2> s = segment_inlet({{0, 0.006}}, {{2, 0}}, 0.012, 0.0008);
    ASSERT_EQ(s.offsets.size(), 15u);
    EXPECT_NEAR(s.normal[0], 1.0, 1e-15);
    EXPECT_NEAR(s.offsets.front()[1], -0.006 + 0.0004, 1e-12);
    EXPECT_NEAR(s.particle_volume() * 15 / s.row_spacing, 0.012, 1e-15);

    const InletShape<3> r = rectangle_inlet({{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, 0.01, 0.005, 0.001);
    ASSERT_EQ(r.offsets.size(), 50u);
    EXPECT_NEAR(r.particle_volume(), 1e-9, 1e-21);
    for (const auto& o : r.offsets) EXPECT_EQ(o[0], 0.0);

    const InletShape<3> c = circle_inlet({{0, 0, 0}}, {{0, 0, 1}}, 0.006, 0.001);
    const double area = std::numbers::pi * 0.006 * 0.006;
    EXPECT_NEAR(double(c.offsets.size()) * 1e-6 / area, 1.0, 0.1);
    EXPECT_NEAR(c.particle_volume(), 1e-9, 1e-21);  // the lattice cell, whatever the count
    EXPECT_NEAR(c.particle_volume() * double(c.offsets.size()) / c.row_spacing, area, 1e-15);
    for (const auto& o : c.offsets) EXPECT_LE(std::hypot(o[0], o[1]), 0.006 - 0.00025 + 1e-12);
}

// Spawning: a row per row spacing of travel, at the gate, into the fluid group, with the
// control particles' state.
TEST(Inlet, SpawnsOneRowPerRowSpacingAtTheGate) {
    const double dp = 0.001, u = 2.0;
    Inlet<2> inlet(segment_inlet({{0, 0}}, {{1, 0}}, 0.01, dp), ShotProfile::constant(u), 3, 1000);
    SolverConfig config;
    config.spacing = dp;
    config.h = 1.3 * dp;
    Particles<2> p = make_particles<2>(config);
    inlet.place(p);
    ASSERT_EQ(p.inlet.size(), 40u);
    EXPECT_EQ(p.fluid.size(), 0u);
    const float* control_row = p.inlet.scalar_data("control_row");
    const VectorRef<2> inlet_x = vector_field<2>(p.inlet, "position");
    std::size_t controls = 0;
    for (std::size_t i = 0; i < p.inlet.size(); ++i) {
        EXPECT_LT(inlet_x[i][0], -0.5 * dp);
        if (control_row[i] > 0) {
            ++controls;
            p.inlet.scalar("density")[i] = 1003;  // as if the fluid pressed on it
        }
    }
    EXPECT_EQ(controls, 10u);
    const double dt = 1e-5;  // 0.02 dp per step
    std::size_t added = 0;
    double t = 0;
    for (int s = 0; s < 249; ++s, t += dt) added += inlet.advance(p, t, dt);
    EXPECT_EQ(added, 40u);  // 4.98 spacings travelled: 4 rows
    EXPECT_EQ(p.fluid.size(), 40u);
    EXPECT_EQ(p.inlet.size(), 40u);  // the inlet set steps back, it is not used up
    EXPECT_NEAR(inlet.travel(), 0.98 * dp, 1e-9);
    EXPECT_NEAR(inlet.injected_mass(), 40 * double(real(1000 * dp * dp)), 1e-15);
    // Every row appears at the gate (x = 0, within one step's travel) and, with no solver
    // moving them here, stays there; each has the control row's state, its half-step copy
    // (the leapfrog's state at t0) too, and the inlet particles' mass.
    const VectorRef<2> x = vector_field<2>(p.fluid, "position"), v_half = vector_field<2>(p.fluid, "velocity_half");
    for (std::size_t i = 0; i < p.fluid.size(); ++i) {
        EXPECT_NEAR(x[i][0], 0.0, 0.021 * dp);
        EXPECT_EQ(p.fluid.scalar("density")[i], real(1003));
        EXPECT_EQ(p.fluid.scalar("density_half")[i], real(1003));
        EXPECT_FLOAT_EQ(v_half[i][0], real(u));
        EXPECT_EQ(p.fluid.scalar("mass")[i], real(inlet.particle_mass()));
    }
    // The control row has travelled 0.98 dp from its home one spacing upstream.
    for (std::size_t i = 0; i < p.inlet.size(); ++i)
        if (control_row[i] > 0) { EXPECT_NEAR(inlet_x[i][0], -0.02 * dp, 1e-7); }
}

// A straight channel, walls on y = 0 and y = 0.01 (fluid one spacing from each), fed through
// a gate of width 0.0095 at x = 0 at 1 m/s, open at x = 0.04 through an outlet box.
Case channel_case(double end_time) {
    return read_case_text(R"(
dimension: 2
particles: {spacing: 0.0005}
fluid: {max_velocity: 1.5}
gravity: [0, 0]
time: {end: )" + std::to_string(end_time) + R"(, output_interval: 0.01}
geometry:
  wall_planes:
    - {axis: y, position: 0, fluid_side: 1, min: [-0.006, 0], max: [0.05, 0]}
    - {axis: y, position: 0.01, fluid_side: -1, min: [-0.006, 0], max: [0.05, 0]}
  outlets:
    - {min: [0.04, -0.01], max: [0.1, 0.02]}
inlet: {shape: segment, centre: [0, 0.005], normal: [1, 0], width: 0.0095, velocity: 1.0}
)", "channel.yaml");
}

TEST(InletChannel, FlowRatePlugProfileRowSpacingAndMassAccounting) {
    const Case c = channel_case(0.06);
    sphcast::Setup<2> setup = build_box_setup<2>(c);
    auto inlet = place_inlet<2>(c, inlet_shape_of<2>(c), setup.particles);
    Simulation<2> sim(solver_config_of(c), std::move(setup.particles), setup.domain, std::move(inlet));
    // The mass flow through the section x = 0.02 m, from the particles' own velocities:
    // (1/d) sum m u over the slab |x - 0.02| < d/2, d = 4 dp, averaged over eleven samples from
    // 0.04 s (the melt has reached the outlet) to 0.06 s: within 2 % of rho0 u W. Unlike the
    // inlet's count below it measures what the solver carries down the channel.
    double section_flow = 0;
    int section_samples = 0;
    for (int k = 0; k <= 10; ++k) {
        const double t = k == 0 ? 0.04 : 0.04 + 0.002 * k;
        while (sim.time() < t - 1e-12) sim.step(t);
        if (k == 0) continue;
        const ParticleGroup& f = sim.particles().fluid;
        const VectorRef<2> xs = vector_field<2>(f, "position"), vs = vector_field<2>(f, "velocity");
        const float* m = f.scalar_data("mass");
        const double slab = 4 * 0.0005;
        double flow = 0;
        for (std::size_t i = 0; i < f.size(); ++i)
            if (std::abs(xs[i][0] - 0.02) < slab / 2) flow += m[i] * vs[i][0] / slab;
        section_flow += flow;
        ++section_samples;
    }
    EXPECT_NEAR(section_flow / section_samples / (1000 * 1.0 * 0.0095), 1.0, 0.02);
    std::printf("mass flow through x = 0.02 m: %.4f of rho0 u W\n", section_flow / section_samples / (1000 * 1.0 * 0.0095));
    const Particles<2>& p = sim.particles();
    // Flow rate against rho0 u W (per unit thickness): within 1 % (whole rows only), and exact
    // once the inlet's travel since its last row is counted.
    const Inlet<2>& in = *sim.inlet();
    const double nominal = 1000 * 1.0 * 0.0095 * 0.06;
    EXPECT_NEAR(in.injected_mass() / nominal, 1.0, 0.01);
    const double per_length = in.particle_mass() * double(in.shape().offsets.size()) / in.shape().row_spacing;
    EXPECT_NEAR((in.injected_mass() + in.travel() * per_length) / nominal, 1.0, 1e-6);
    // Mass accounting: injected = inside + outflow, exactly.
    const float* mass = p.fluid.scalar_data("mass");
    double inside = 0;
    for (std::size_t i = 0; i < p.fluid.size(); ++i) inside += mass[i];
    EXPECT_GT(sim.outflow_mass(), 0.0);
    EXPECT_EQ(sim.inlet()->injected_mass(), inside + sim.outflow_mass());
    // Plug profile just downstream of the gate, 0.002 < x < 0.004: every particle within 5 %
    // of the gate velocity along x, and no cross flow above 5 %.
    // Row spacing there: nearest-neighbour distance among the fluid and the inlet set within
    // 10 % of dp (no gaps, no overlaps).
    const VectorRef<2> x = vector_field<2>(p.fluid, "position"), v = vector_field<2>(p.fluid, "velocity");
    const VectorRef<2> x_inlet = vector_field<2>(p.inlet, "position");
    int sampled = 0;
    for (std::size_t i = 0; i < p.fluid.size(); ++i) {
        if (x[i][0] < 0.002 || x[i][0] > 0.004) continue;
        ++sampled;
        EXPECT_NEAR(v[i][0], 1.0, 0.05) << "at y = " << x[i][1];
        EXPECT_LT(std::abs(v[i][1]), 0.05);
        double nearest = 1e9;
        for (std::size_t j = 0; j < p.fluid.size(); ++j)
            if (j != i) nearest = std::min(nearest, double(norm(x[j] - x[i])));
        for (std::size_t j = 0; j < p.inlet.size(); ++j) nearest = std::min(nearest, double(norm(x_inlet[j] - x[i])));
        EXPECT_NEAR(nearest / 0.0005, 1.0, 0.1) << "at (" << x[i][0] << ", " << x[i][1] << ")";
    }
    EXPECT_GT(sampled, 50);
    EXPECT_LT(sim.max_density_deviation(), 0.01);
}

}  // namespace
