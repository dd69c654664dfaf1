// Leapfrog, Eqs. 10-12, driven the way Simulation::step drives it: predict (Eq. 11) with the
// previous step, evaluate the rates at t, then advance over the mid-points (Eq. 12).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <utility>

#include "sphcast/integrate/leapfrog.hpp"
#include "sphcast/particles/particle_set.hpp"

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

// Time step as a function of the time at the start of the step.
using StepRule = std::function<double(double)>;

// Steps to t_end with `rates` filling acceleration and density rate at t, each step clipped
// so the last lands on t_end (as Simulation::step does with t_limit).
template <int D, typename Rates>
double run(ParticleSet<D>& p, const StepRule& dt_of, double t_end, Rates&& rates) {
    double t = 0, dt_prev = 0;
    while (t < t_end * (1 - 1e-12)) {
        leapfrog_predict(p, dt_prev);
        rates(p, t);
        const double dt = std::min(dt_of(t), t_end - t);
        leapfrog_advance(p, dt_prev, dt);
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
    ParticleSet<1> p;
    p.add(Kind::fluid, Vec<1>{{0}}, Vec<1>{{real(omega)}}, 1, 1000);
    double dt_max = 0;
    const StepRule tracked = [&](double t) { const double dt = dt_of(t); dt_max = std::max(dt_max, dt); return dt; };
    run(p, tracked, period, [](ParticleSet<1>& q, double) { q.acceleration[0][0] = real(-omega * omega * q.position[0][0]); });
    return {std::abs(double(p.position[0][0]) - std::sin(omega * period)), dt_max};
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
    ParticleSet<2> p;
    p.add(Kind::fluid, Vec<2>{{real(x0), 0}}, Vec<2>{{0, real(v0)}}, 1, real(rho0));
    int steps = 0;
    auto tol = [&](double magnitude) { return 2 * (steps + 1) * 1.2e-7 * magnitude; };
    const double t = run(p, [](double s) { return 0.002 + 0.001 * std::cos(37 * s); }, 0.3, [&](ParticleSet<2>& q, double s) {
        EXPECT_NEAR(q.density[0], rho0 + rate * s, tol(rho0)) << "predicted density at t = " << s;
        EXPECT_NEAR(q.velocity[0][1], v0 + g * s, tol(2)) << "predicted velocity at t = " << s;
        EXPECT_NEAR(q.position[0][1], v0 * s + 0.5 * g * s * s, tol(0.2)) << "position at t = " << s;
        q.acceleration[0] = Vec<2>{{0, real(g)}};
        q.density_rate[0] = real(rate);
        ++steps;
    });
    EXPECT_GT(steps, 100);
    EXPECT_EQ(p.position[0][0], real(x0));  // no acceleration along x
    EXPECT_NEAR(p.position[0][1], v0 * t + 0.5 * g * t * t, tol(0.2));
}

// Eq. 10 from the initial state, with the XSPH velocity in the drift; walls never move.
TEST_F(LeapfrogExact, FirstStepAndOnlyFluidMoves) {
    ParticleSet<2> p;
    const std::size_t fluid = p.add(Kind::fluid, Vec<2>{{1, 2}}, Vec<2>{{0.5f, 0}}, 1, 1000);
    const std::size_t wall = p.add(Kind::wall, Vec<2>{{3, 4}}, Vec<2>{}, 1, 1000);
    leapfrog_predict(p, 0);  // dt_prev = 0: the state at t0 is the initial state
    EXPECT_EQ(p.velocity[fluid][0], 0.5f);
    EXPECT_EQ(p.density[fluid], 1000.0f);
    for (std::size_t i : {fluid, wall}) {
        p.acceleration[i] = Vec<2>{{2, -4}};
        p.density_rate[i] = 100;
        p.xsph_velocity[i] = Vec<2>{{-0.1f, 0.2f}};
    }
    const double dt = 0.01;
    leapfrog_advance(p, 0, dt);
    // v_1/2 = v0 + a dt / 2, x1 = x0 + (v_1/2 + xsph) dt, rho_1/2 = rho0 + drho dt / 2.
    EXPECT_FLOAT_EQ(p.velocity_half[fluid][0], 0.5f + 2 * 0.005f);
    EXPECT_FLOAT_EQ(p.velocity_half[fluid][1], -4 * 0.005f);
    EXPECT_FLOAT_EQ(p.position[fluid][0], 1 + (0.51f - 0.1f) * 0.01f);
    EXPECT_FLOAT_EQ(p.position[fluid][1], 2 + (-0.02f + 0.2f) * 0.01f);
    EXPECT_FLOAT_EQ(p.density_half[fluid], 1000.5f);
    EXPECT_EQ(p.position[wall], (Vec<2>{{3, 4}}));
    EXPECT_EQ(p.velocity_half[wall], Vec<2>{});
    EXPECT_EQ(p.density_half[wall], 1000.0f);
}

}  // namespace
}  // namespace sphcast
