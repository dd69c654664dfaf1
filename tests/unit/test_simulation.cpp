// Whole-step properties of Simulation on small cases read from YAML text: mass is conserved,
// fluid stays inside the walls, results do not depend on the thread count, and a uniformly
// translating periodic block keeps its velocity (Galilean invariance).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "sphcast/analysis/dam_break.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

#include "../support/kept_fields.hpp"

namespace sphcast {
namespace {

// A water column (0.06 x 0.12 m, dp = 4 mm: ~450 fluid and ~400 wall particles)
// collapsing in a 0.16 m tank, so the front hits the far wall within the run.
const std::string dam_2d =
    "name: small_dam_2d\n"
    "dimension: 2\n"
    "particles: {spacing: 0.004}\n"
    "fluid: {max_velocity: 2.0}\n"
    "time: {end: 1.0, output_interval: 0.1}\n"
    "geometry:\n"
    "  fluid_boxes: [{min: [0, 0], max: [0.06, 0.12]}]\n"
    "  wall_boxes: [{min: [0, 0], max: [0.16, 0.16], open: ['+y']}]\n";

// The same in 3D, one tank width of 4 dp (~100 fluid, ~1800 wall particles).
const std::string dam_3d =
    "name: small_dam_3d\n"
    "dimension: 3\n"
    "particles: {spacing: 0.01}\n"
    "fluid: {max_velocity: 2.0}\n"
    "time: {end: 1.0, output_interval: 0.1}\n"
    "geometry:\n"
    "  fluid_boxes: [{min: [0, 0, 0], max: [0.04, 0.04, 0.08]}]\n"
    "  wall_boxes: [{min: [0, 0, 0], max: [0.1, 0.04, 0.12], open: ['+z']}]\n";

// Walls' inner surfaces of the tanks above, per axis; +y (2D) / +z (3D) is open.
template <int D>
struct Tank {
    std::array<double, D> lo{}, hi{};
};

template <int D>
struct CaseRun {
    Case c;
    Particles<D> initial;
    Particles<D> final;
    double time = 0;
    std::size_t steps = 0;
};

// Index of each id in a group.
std::map<std::uint32_t, std::size_t> index_by_id(const ParticleGroup& g) {
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    std::map<std::uint32_t, std::size_t> at;
    for (std::size_t k = 0; k < g.size(); ++k) at[id[k]] = k;
    return at;
}

// Runs `steps` steps with `threads` OpenMP threads; `each_step` sees the state after each one.
template <int D>
CaseRun<D> run_case(const std::string& yaml, int steps, int threads,
                    const std::function<void(const Particles<D>&)>& each_step = {}) {
    CaseRun<D> r;
    r.c = read_case_text(yaml, "test_simulation.yaml");
    const Setup<D> setup = build_box_setup<D>(r.c);
    r.initial = setup.particles;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    Simulation<D> sim(solver_config_of(r.c), setup.particles, setup.domain);
    for (int s = 0; s < steps; ++s) {
        sim.step(r.c.end_time);
        if (each_step) each_step(sim.particles());
        if (::testing::Test::HasFatalFailure()) break;  // one report, not one per remaining step
    }
    omp_set_num_threads(saved);
    r.final = sim.particles();
    r.time = sim.time();
    r.steps = sim.steps();
    return r;
}

double total_mass(const ParticleGroup& g) {
    const float* mass = g.scalar_data("mass");
    double m = 0;
    for (std::size_t i = 0; i < g.size(); ++i) m += mass[i];  // equal floats: the double sum is exact in any order
    return m;
}

// Every group keeps its particles (no particle changes group) and each its mass.
template <int D>
void expect_mass_conserved(const CaseRun<D>& r) {
    ASSERT_EQ(r.final.size(), r.initial.size());
    auto group = [](const ParticleGroup& initial, const ParticleGroup& final) {
        ASSERT_EQ(final.size(), initial.size()) << initial.name();
        EXPECT_EQ(total_mass(final), total_mass(initial)) << initial.name();
        const auto final_at = index_by_id(final);
        const std::uint32_t* id = integer_field<std::uint32_t>(initial, "id");
        const float *m0 = initial.scalar_data("mass"), *m1 = final.scalar_data("mass");
        for (std::size_t i = 0; i < initial.size(); ++i) {
            const auto it = final_at.find(id[i]);
            ASSERT_NE(it, final_at.end()) << initial.name() << " id " << id[i] << " left its group";
            EXPECT_EQ(m1[it->second], m0[i]) << initial.name() << " id " << id[i];
        }
    };
    group(r.initial.fluid, r.final.fluid);
    group(r.initial.inlet, r.final.inlet);
    group(r.initial.wall, r.final.wall);
}

// Checks after every step that each fluid particle is finite and inside the tank, more than
// dp/4 from the first wall row (a particle that close has gone through the Eq. 9 repulsion;
// the closest seen is 0.78 dp); records the largest x reached, to show the front hit the far wall.
template <int D>
std::function<void(const Particles<D>&)> inside_tank(const Tank<D>& tank, int open_axis, double dp, double& max_x) {
    return [&tank, open_axis, dp, &max_x](const Particles<D>& p) {
        const VectorRef<D> x = vector_field<D>(p.fluid, "position");
        const std::uint32_t* id = integer_field<std::uint32_t>(p.fluid, "id");
        for (std::size_t i = 0; i < p.fluid.size(); ++i) {
            for (int a = 0; a < D; ++a) {
                const double xa = x.c[a][i];
                ASSERT_TRUE(std::isfinite(xa)) << "fluid id " << id[i];
                ASSERT_GT(xa, tank.lo[a] + dp / 4) << "fluid id " << id[i] << " at the -" << a << " wall";
                if (a != open_axis) {
                    ASSERT_LT(xa, tank.hi[a] - dp / 4) << "fluid id " << id[i] << " at the +" << a << " wall";
                }
            }
            max_x = std::max(max_x, double(x.c[0][i]));
        }
    };
}

TEST(SimulationDamBreak, MassConservedAndFluidStaysInTank2D) {
    const Tank<2> tank{{0, 0}, {0.16, 0.16}};
    double max_x = 0;
    const CaseRun<2> r = run_case<2>(dam_2d, 1300, 1, inside_tank<2>(tank, 1, 0.004, max_x));
    expect_mass_conserved(r);
    EXPECT_GT(r.initial.fluid.size(), 400u);
    EXPECT_GT(max_x, 0.16 - 0.004) << "the front never reached the far wall by t = " << r.time;  // t = 0.12 s
}

TEST(SimulationDamBreak, MassConservedAndFluidStaysInTank3D) {
    const Tank<3> tank{{0, 0, 0}, {0.1, 0.04, 0.12}};
    double max_x = 0;
    const CaseRun<3> r = run_case<3>(dam_3d, 200, 1, inside_tank<3>(tank, 2, 0.01, max_x));
    expect_mass_conserved(r);
    EXPECT_GT(r.initial.fluid.size(), 90u);
    // The front against Martin & Moyce's Z(T) (a = 0.04 m, n^2 = 2, as the case): four
    // particles across the column, so the raw-RMS bar of the validation runs, 15 %.
    const double a = 0.04, T = r.time * std::sqrt(2 * 9.81 / a);
    const std::vector<FrontSample> e = read_front_csv(std::string(SPHCAST_SOURCE_DIR) + "/cases/data/martin_moyce_n2_front.csv");
    double z_exp = 0;
    for (std::size_t i = 1; i < e.size(); ++i)
        if (e[i - 1].T <= T && T <= e[i].T) z_exp = e[i - 1].Z + (e[i].Z - e[i - 1].Z) * (T - e[i - 1].T) / (e[i].T - e[i - 1].T);
    const double z = dam_break_front<3>(r.final.fluid, 0.01, 0.0) / a;
    std::printf("3D dam break at T = %.2f: front Z = %.3f against %.3f measured (%+.1f %%)\n", T, z, z_exp, 100 * (z / z_exp - 1));
    EXPECT_NEAR(z / z_exp, 1.0, 0.15);
    EXPECT_LE(max_x, z * a);  // no fluid ahead of the front the analysis finds
}

// Each particle's sums run over its own neighbours in a fixed order and the reductions are
// min/max, so 1 and 2 threads must agree bit for bit (MLS every 30 steps included) in every
// kept field of every group.
template <int D>
void expect_thread_count_independent(const std::string& yaml, int steps) {
    const CaseRun<D> one = run_case<D>(yaml, steps, 1), two = run_case<D>(yaml, steps, 2);
    ASSERT_EQ(one.final.size(), two.final.size());
    EXPECT_EQ(one.time, two.time);
    EXPECT_EQ(one.steps, two.steps);
    test::expect_kept_fields_identical(one.final, two.final, test::Pairing::by_id);
    const auto initial_at = index_by_id(one.initial.fluid);
    const VectorRef<D> x = vector_field<D>(one.final.fluid, "position"), x0 = vector_field<D>(one.initial.fluid, "position");
    const std::uint32_t* id = integer_field<std::uint32_t>(one.final.fluid, "id");
    std::size_t moved = 0;
    for (std::size_t i = 0; i < one.final.fluid.size(); ++i) moved += !(x[i] == x0[initial_at.at(id[i])]);
    EXPECT_EQ(moved, one.final.fluid.size());  // the comparison is of a flow, not a still state
}

TEST(SimulationDeterminism, OneAndTwoThreadsAgreeBitForBit2D) { expect_thread_count_independent<2>(dam_2d, 300); }
TEST(SimulationDeterminism, OneAndTwoThreadsAgreeBitForBit3D) { expect_thread_count_independent<3>(dam_3d, 100); }

// Fluid filling a fully periodic box, moving uniformly, without gravity: every pair has
// v_ij = 0 and the MLS filter reproduces the uniform density, so nothing may change but the
// positions, which drift by v t modulo the box (more than one box length here).
template <int D>
std::string translating_block(const std::string& vector_zero, const std::string& corner, const std::string& velocity,
                              const std::string& axes) {
    return "name: translating_block\n"
           "dimension: " + std::to_string(D) + "\n"
           "particles: {spacing: 0.01}\n"
           "fluid: {max_velocity: 0.5}\n"
           "gravity: " + vector_zero + "\n"
           "time: {end: 10.0, output_interval: 1.0}\n"
           "domain: {periodic: " + axes + ", min: " + vector_zero + ", max: " + corner + "}\n"
           "geometry:\n"
           "  fluid_boxes: [{min: " + vector_zero + ", max: " + corner + ", velocity: " + velocity + "}]\n";
}

template <int D>
void expect_uniform_translation(const std::string& yaml, const Vec<D, double>& v0, double box, int steps) {
    const CaseRun<D> r = run_case<D>(yaml, steps, 1);
    EXPECT_EQ(r.final.fluid.size(), r.final.size());
    EXPECT_EQ(r.final.fluid.size(), r.initial.fluid.size());
    EXPECT_GT(norm(v0) * r.time, box) << "the block should drift across the periodic boundary";
    const double speed = norm(v0);
    // Position: one float rounding of a coordinate below `box` per step.
    const double position_tol = 2.0 * steps * 6e-8 * box;
    const ParticleGroup &f = r.final.fluid, &f0 = r.initial.fluid;
    const VectorRef<D> x = vector_field<D>(f, "position"), x0 = vector_field<D>(f0, "position");
    const VectorRef<D> v = vector_field<D>(f, "velocity"), v_half = vector_field<D>(f, "velocity_half");
    const float* density = f.scalar_data("density");
    const std::uint32_t* id = integer_field<std::uint32_t>(f, "id");
    const auto initial_at = index_by_id(f0);
    for (std::size_t i = 0; i < f.size(); ++i) {
        const std::size_t k = initial_at.at(id[i]);
        for (int a = 0; a < D; ++a) {
            EXPECT_NEAR(v_half.c[a][i], v0[a], 1e-6 * speed) << "id " << id[i];
            EXPECT_NEAR(v.c[a][i], v0[a], 1e-6 * speed) << "id " << id[i];
            double drift = x.c[a][i] - (x0.c[a][k] + v0[a] * r.time);
            drift -= box * std::round(drift / box);
            EXPECT_NEAR(drift, 0.0, position_tol) << "id " << id[i] << ", axis " << a;
        }
        EXPECT_NEAR(density[i], 1000.0, 1e-6 * 1000) << "id " << id[i];
    }
}

TEST(SimulationGalilean, UniformTranslationInPeriodicBoxKeepsVelocity2D) {
    const std::string yaml = translating_block<2>("[0, 0]", "[0.1, 0.1]", "[0.3, -0.2]", "[x, y]");
    expect_uniform_translation<2>(yaml, Vec<2, double>{{0.3, -0.2}}, 0.1, 400);
}

TEST(SimulationGalilean, UniformTranslationInPeriodicBoxKeepsVelocity3D) {
    const std::string yaml = translating_block<3>("[0, 0, 0]", "[0.09, 0.09, 0.09]", "[0.3, -0.2, 0.1]", "[x, y, z]");
    expect_uniform_translation<3>(yaml, Vec<3, double>{{0.3, -0.2, 0.1}}, 0.09, 300);
}

// Fluid boxes that share a face, and one that overlaps another, fill their union once: the
// nodes of the union's lattice, no two particles closer than a spacing (a shared face placed
// twice gave pairs at one point, which never separate).
TEST(BoxSetup, TouchingAndOverlappingFluidBoxesFillTheirUnionOnce) {
    const Case c = read_case_text("dimension: 2\n"
                                  "particles: {spacing: 0.004}\n"
                                  "fluid: {max_velocity: 2.0}\n"
                                  "gravity: [0, 0]\n"
                                  "time: {end: 0.1, output_interval: 0.1}\n"
                                  "geometry:\n"
                                  "  fluid_boxes:\n"
                                  "    - {min: [0, 0], max: [0.06, 0.04]}\n"
                                  "    - {min: [0, 0.04], max: [0.06, 0.08]}\n"
                                  "    - {min: [0.02, 0.02], max: [0.06, 0.06]}\n",
                                  "stacked.yaml");
    const sphcast::Setup<2> s = build_box_setup<2>(c);
    const ParticleGroup& f = s.particles.fluid;
    EXPECT_EQ(f.size(), 16u * 21u);  // nodes of [0, 0.06] x [0, 0.08] at 4 mm
    double closest = 1e9;
    for (std::size_t i = 0; i < f.size(); ++i)
        for (std::size_t j = i + 1; j < f.size(); ++j)
            closest = std::min(closest, double(norm(vector_at<2>(f, "position", i) - vector_at<2>(f, "position", j))));
    EXPECT_NEAR(closest, 0.004, 1e-6);
}

// Wall boxes that share a face place its walls once. Two tanks joined through an open face make
// the walls of the one tank round both (the same particles, same count); joined by a closed
// face, one wall between them: in either case no two wall particles closer than a spacing
// (before, the shared face's nodes came twice, at one point).
TEST(BoxSetup, WallBoxesSharingAFacePlaceItsWallsOnce) {
    auto setup = [](const std::string& boxes) {
        return build_box_setup<2>(read_case_text("dimension: 2\n"
                                                 "particles: {spacing: 0.004}\n"
                                                 "fluid: {max_velocity: 2.0}\n"
                                                 "time: {end: 0.1, output_interval: 0.1}\n"
                                                 "geometry:\n"
                                                 "  fluid_boxes:\n"
                                                 "    - {min: [0.01, 0.01], max: [0.03, 0.03]}\n"
                                                 "  wall_boxes:\n" + boxes,
                                                 "tanks.yaml"));
    };
    auto closest = [](const ParticleGroup& w) {
        double d = 1e9;
        for (std::size_t i = 0; i < w.size(); ++i)
            for (std::size_t j = i + 1; j < w.size(); ++j)
                d = std::min(d, double(norm(vector_at<2>(w, "position", i) - vector_at<2>(w, "position", j))));
        return d;
    };
    const auto joined = setup("    - {min: [0, 0], max: [0.04, 0.04], open: ['+x', '+y']}\n"
                              "    - {min: [0.04, 0], max: [0.08, 0.04], open: ['-x', '+y']}\n");
    const auto whole = setup("    - {min: [0, 0], max: [0.08, 0.04], open: ['+y']}\n");
    const ParticleGroup &a = joined.particles.wall, &b = whole.particles.wall;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_NEAR(closest(a), 0.004, 1e-6);
    auto sorted = [](const ParticleGroup& w) {
        std::vector<std::array<long, 2>> x;
        for (std::size_t i = 0; i < w.size(); ++i) {
            const Vec<2> p = vector_at<2>(w, "position", i);
            x.push_back({std::lround(p[0] / 1e-4), std::lround(p[1] / 1e-4)});
        }
        std::sort(x.begin(), x.end());
        return x;
    };
    EXPECT_EQ(sorted(a), sorted(b));
    const auto apart = setup("    - {min: [0, 0], max: [0.04, 0.04], open: ['+y']}\n"
                             "    - {min: [0.04, 0], max: [0.08, 0.04], open: ['+y']}\n");
    EXPECT_NEAR(closest(apart.particles.wall), 0.004, 1e-6);
}

}  // namespace
}  // namespace sphcast
