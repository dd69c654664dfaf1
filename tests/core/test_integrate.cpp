// Leapfrog, Eqs. 10-12, driven the way Simulation::step drives it: the rates at t from the
// current state, then leapfrog_advance, which kicks the half-step fields over the mid-points
// (Eq. 12), drifts the positions and predicts the state at t + dt (Eq. 11).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <utility>

#include "sphcast/core/particle_group.hpp"
#include "sphcast/integrate/leapfrog.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

constexpr double omega = 2 * std::numbers::pi;  // period 1 s
constexpr double period = 1.0;

// One particle: with several OpenMP threads, fork and join would dominate the run time
// (badly so on a loaded machine), so these tests run the loops on one thread.
class SingleThreaded : public ::testing::Test {
protected:
    void SetUp() override { saved_ = omp_get_max_threads(); omp_set_num_threads(1); }
    void TearDown() override { omp_set_num_threads(saved_); }
private:
    int saved_ = 1;
};
using LeapfrogOscillator = SingleThreaded;
using LeapfrogExact = SingleThreaded;

// One particle in a group with the melt's integrated fields (physics/flow_fields.hpp):
// position, velocity and density, the half-step copies holding the initial state at t0.
template <int D>
ParticleGroup integrated_particle(const Vec<D>& x, const Vec<D>& v, real rho) {
    ParticleGroup g("fluid");
    g.declare({"position", FieldType::f32, D, FieldRole::state, true, ""});
    g.declare_integrated("velocity", D, "acceleration", true);
    g.declare_integrated("density", 1, "density_rate", true);
    g.append();
    vector_field<D>(g, "position").set(0, x);
    vector_field<D>(g, "velocity").set(0, v);
    vector_field<D>(g, "velocity_half").set(0, v);
    g.scalar("density")[0] = rho;
    g.scalar("density_half")[0] = rho;
    return g;
}

// Time step as a function of the time at the start of the step.
using StepRule = std::function<double(double)>;

// Steps to t_end with `rates` filling acceleration and density rate at t, each step clipped
// so the last lands on t_end (as Simulation::step does with t_limit).
template <int D, typename Rates>
double run(ParticleGroup& g, const StepRule& dt_of, double t_end, Rates&& rates) {
    double t = 0, dt_prev = 0;
    while (t < t_end * (1 - 1e-12)) {
        rates(g, t);
        const double dt = std::min(dt_of(t), t_end - t);
        leapfrog_advance<D>(g, dt_prev, dt);
        t += dt;
        dt_prev = dt;
    }
    return t;
}

// x = 0, v = omega at t = 0, so x(t) = sin(omega t). At one period x = 0 again and the
// position error there is the phase error, omega^3 dt^2 T / 24 for a fixed step: second order
// (the amplitude error would only enter at fourth order, through cos of the phase).
// Returns the error and the largest step taken.
std::pair<double, double> oscillator_error(const StepRule& dt_of) {
    ParticleGroup g = integrated_particle<1>(Vec<1>{{0}}, Vec<1>{{real(omega)}}, 1000);
    double dt_max = 0;
    const StepRule tracked = [&](double t) { const double dt = dt_of(t); dt_max = std::max(dt_max, dt); return dt; };
    run<1>(g, tracked, period, [](ParticleGroup& q, double) {
        vector_field<1>(q, "acceleration").set(0, Vec<1>{{real(-omega * omega * vector_field<1>(q, "position")[0][0])}});
    });
    return {std::abs(double(vector_field<1>(g, "position")[0][0]) - std::sin(omega * period)), dt_max};
}

// Errors for base steps T/n, T/2n, T/4n: each halving must divide the error by 4 (3.5-4.5),
// and the error must stay below the fixed-step phase error of the largest step (+10%).
void expect_second_order(const std::function<StepRule(double)>& rule, int n, const std::string& what) {
    double previous = 0;
    for (int k = 0; k < 3; ++k) {
        const auto [e, dt_max] = oscillator_error(rule(period / (n << k)));
        ::testing::Test::RecordProperty(what + "_error_n" + std::to_string(n << k), std::to_string(e));
        EXPECT_LT(e, 1.1 * std::pow(omega, 3) * period * dt_max * dt_max / 24) << what << ": dt_max " << dt_max;
        if (k > 0) {
            const double ratio = previous / e;
            ::testing::Test::RecordProperty(what + "_ratio_" + std::to_string(k), std::to_string(ratio));
            EXPECT_GT(ratio, 3.5) << what << ": dt = T/" << (n << k) << ", errors " << previous << " -> " << e;
            EXPECT_LT(ratio, 4.5) << what << ": dt = T/" << (n << k) << ", errors " << previous << " -> " << e;
        }
        previous = e;
    }
}

TEST_F(LeapfrogOscillator, SecondOrderWithFixedStep) {
    expect_second_order([](double base) { return StepRule([base](double) { return base; }); }, 50, "fixed");
}

// dt growing smoothly by 50% over the period (as dt follows the flow in a run). A periodic
// dt would not do: with the kick over dt instead of (dt_prev + dt) / 2, the first-order error
// telescopes away over a period of dt, whereas here the ratio drops to 2.2.
TEST_F(LeapfrogOscillator, SecondOrderWithVariableStep) {
    expect_second_order([](double base) { return StepRule([base](double t) { return base * (1 + 0.5 * t / period); }); },
                        50, "variable");
}

// Constant rates are integrated exactly for any step sequence: the predicted state at t_n
// is rho0 + r t_n and v0 + g t_n, the position x0 + v0 t + g t^2 / 2. Tolerance: the float
// fields take a couple of roundings (1.2e-7 relative each) per step.
TEST_F(LeapfrogExact, ConstantRatesWithVaryingSteps) {
    const double g = -9.81, v0 = 1.5, x0 = 0.2, rho0 = 1000, rate = 40;
    ParticleGroup p = integrated_particle<2>(Vec<2>{{real(x0), 0}}, Vec<2>{{0, real(v0)}}, real(rho0));
    int steps = 0;
    auto tol = [&](double magnitude) { return 2 * (steps + 1) * 1.2e-7 * magnitude; };
    const double t = run<2>(p, [](double s) { return 0.002 + 0.001 * std::cos(37 * s); }, 0.3, [&](ParticleGroup& q, double s) {
        EXPECT_NEAR(q.scalar("density")[0], rho0 + rate * s, tol(rho0)) << "predicted density at t = " << s;
        EXPECT_NEAR(vector_field<2>(q, "velocity")[0][1], v0 + g * s, tol(2)) << "predicted velocity at t = " << s;
        EXPECT_NEAR(vector_field<2>(q, "position")[0][1], v0 * s + 0.5 * g * s * s, tol(0.2)) << "position at t = " << s;
        vector_field<2>(q, "acceleration").set(0, Vec<2>{{0, real(g)}});
        q.scalar("density_rate")[0] = real(rate);
        ++steps;
    });
    EXPECT_GT(steps, 100);
    EXPECT_EQ(vector_field<2>(p, "position")[0][0], real(x0));  // no acceleration along x
    EXPECT_NEAR(vector_field<2>(p, "position")[0][1], v0 * t + 0.5 * g * t * t, tol(0.2));
}

// Eq. 10 from the initial state, with the XSPH velocity in the drift, over the groups of a run
// as Simulation::step advances them: only the melt has half-step fields, so only it moves; the
// walls keep their place even with a (no-slip) velocity, and so does the inlet set, which the
// inlet moves.
TEST_F(LeapfrogExact, FirstStepAndOnlyFluidMoves) {
    Particles<2> p = make_particles<2>(SolverConfig{});
    ASSERT_TRUE(p.fluid.has("xsph_velocity"));
    ASSERT_FALSE(p.wall.has("velocity_half"));
    ASSERT_FALSE(p.inlet.has("velocity_half"));
    const std::size_t fluid = add_fluid_particle<2>(p, Vec<2>{{1, 2}}, Vec<2>{{0.5f, 0}}, 1, 1000);
    const std::size_t wall = add_wall_particle<2>(p, Vec<2>{{3, 4}}, 1, 1000, Vec<2>{{0, 1}}, 0);
    vector_field<2>(p.wall, "velocity").set(wall, Vec<2>{{0.7f, -0.3f}});
    const std::size_t inlet = p.inlet.append();
    vector_field<2>(p.inlet, "position").set(inlet, Vec<2>{{-1, 0}});
    vector_field<2>(p.inlet, "velocity").set(inlet, Vec<2>{{2, 0}});
    p.inlet.scalar("density")[inlet] = 1000;
    vector_field<2>(p.fluid, "acceleration").set(fluid, Vec<2>{{2, -4}});
    p.fluid.scalar("density_rate")[fluid] = 100;
    vector_field<2>(p.fluid, "xsph_velocity").set(fluid, Vec<2>{{-0.1f, 0.2f}});
    const double dt = 0.01;
    p.for_each_group([&](ParticleGroup& g) { leapfrog_advance<2>(g, 0, dt); });
    // v_1/2 = v0 + a dt / 2, x1 = x0 + (v_1/2 + xsph) dt, rho_1/2 = rho0 + drho dt / 2, and the
    // predicted v1 = v_1/2 + a dt / 2, rho1 = rho_1/2 + drho dt / 2.
    const VectorRef<2> v_half = vector_field<2>(p.fluid, "velocity_half"), v = vector_field<2>(p.fluid, "velocity");
    const VectorRef<2> x = vector_field<2>(p.fluid, "position");
    EXPECT_FLOAT_EQ(v_half[fluid][0], 0.5f + 2 * 0.005f);
    EXPECT_FLOAT_EQ(v_half[fluid][1], -4 * 0.005f);
    EXPECT_FLOAT_EQ(x[fluid][0], 1 + (0.51f - 0.1f) * 0.01f);
    EXPECT_FLOAT_EQ(x[fluid][1], 2 + (-0.02f + 0.2f) * 0.01f);
    EXPECT_FLOAT_EQ(p.fluid.scalar("density_half")[fluid], 1000.5f);
    EXPECT_FLOAT_EQ(v[fluid][0], 0.5f + 2 * 0.01f);
    EXPECT_FLOAT_EQ(v[fluid][1], -4 * 0.01f);
    EXPECT_FLOAT_EQ(p.fluid.scalar("density")[fluid], 1001.0f);
    EXPECT_EQ(vector_field<2>(p.wall, "position")[wall], (Vec<2>{{3, 4}}));
    EXPECT_EQ(vector_field<2>(p.wall, "velocity")[wall], (Vec<2>{{0.7f, -0.3f}}));
    EXPECT_EQ(p.wall.scalar("density")[wall], 1000.0f);
    EXPECT_EQ(vector_field<2>(p.inlet, "position")[inlet], (Vec<2>{{-1, 0}}));
    EXPECT_EQ(vector_field<2>(p.inlet, "velocity")[inlet], (Vec<2>{{2, 0}}));
    EXPECT_EQ(p.inlet.scalar("density")[inlet], 1000.0f);
}

}  // namespace
}  // namespace sphcast
