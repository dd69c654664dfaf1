// Conservation: every pair term of the momentum equation is antisymmetric, so in a periodic
// box without walls or gravity the total force sum m a vanishes to round-off, for the paper's
// terms, the Riemann solver and Morris' viscous term alike; and the modern terms keep the
// energy (kinetic plus the Tait equation's elastic energy) of an inviscid flow over a thousand
// steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

constexpr double dp = 0.01;

SolverConfig periodic_config() {
    SolverConfig c;
    c.spacing = dp;
    c.h = double(real(1.3 * dp));
    c.sound_speed = 20;
    c.viscosity = 1e-3;
    c.gravity = {0, 0, 0};
    c.lj = {real(4), real(dp), 12, 4};
    return c;
}

template <int D>
Domain<D> periodic_box(int n) {
    Domain<D> d;
    for (int a = 0; a < D; ++a) {
        d.periodic[a] = true;
        d.min[a] = 0;
        d.max[a] = n * dp;
    }
    return d;
}

// n^D particles on the lattice of the periodic box, with the velocity and density of
// `state(x, v, rho)`.
template <int D, class State>
Particles<D> box_of(const SolverConfig& c, int n, State&& state) {
    Particles<D> p = make_particles<D>(c);
    const real m = real(c.rest_density * std::pow(dp, D));
    int total = 1;
    for (int a = 0; a < D; ++a) total *= n;
    for (int k = 0; k < total; ++k) {
        Vec<D> x, v;
        int r = k;
        for (int a = 0; a < D; ++a) { x[a] = real((r % n + 0.5) * dp); r /= n; }
        real rho = real(c.rest_density);
        state(x, v, rho);
        add_fluid_particle<D>(p, x, v, m, rho);
    }
    return p;
}

// |sum m a| over sum |m a| after one step of random velocities and densities.
template <int D>
double momentum_imbalance(SolverConfig c) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    Particles<D> p = box_of<D>(c, D == 2 ? 24 : 10, [&](const Vec<D>&, Vec<D>& v, real& rho) {
        for (int a = 0; a < D; ++a) v[a] = u(rng);
        rho = real(c.rest_density * (1 + 0.01 * u(rng)));
    });
    Simulation<D> sim(c, std::move(p), periodic_box<D>(D == 2 ? 24 : 10));
    sim.step(1.0);
    const ParticleGroup& f = sim.particles().fluid;
    const float* m = f.scalar_data("mass");
    Vec<D, double> total{};
    double scale = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        const Vec<D> a = vector_at<D>(f, "acceleration", i);
        for (int k = 0; k < D; ++k) total[k] += double(m[i]) * a[k];
        scale += double(m[i]) * norm(a);
    }
    EXPECT_GT(scale, 0);
    return norm(total) / scale;
}

// Measured: 1e-8 to 4e-8 for every variant (float sums, about 20 to 70 neighbours each).
TEST(Conservation, PairForcesCancelInAPeriodicBox) {
    SolverConfig paper = periodic_config();
    EXPECT_LT(momentum_imbalance<2>(paper), 1e-6);
    EXPECT_LT(momentum_imbalance<3>(paper), 1e-6);
    SolverConfig modern = paper;
    modern.density_diffusion = DensityDiffusionChoice::fourtakas;
    modern.kernel = KernelChoice::wendland_c2;
    modern.av_alpha = 0.02;
    EXPECT_LT(momentum_imbalance<2>(modern), 1e-6);
    EXPECT_LT(momentum_imbalance<3>(modern), 1e-6);
    SolverConfig riemann = paper;
    riemann.flux = FluxChoice::riemann;
    EXPECT_LT(momentum_imbalance<2>(riemann), 1e-6);
    EXPECT_LT(momentum_imbalance<3>(riemann), 1e-6);
    // Morris' viscous term, viscous enough to weigh as much as the pressure (nu = 0.01 m^2/s).
    SolverConfig morris = modern;
    morris.viscous_form = ViscousForm::morris;
    morris.viscosity = 10;
    const double morris_2d = momentum_imbalance<2>(morris), morris_3d = momentum_imbalance<3>(morris);
    std::printf("Morris' viscous term: %.1e (2D), %.1e (3D)\n", morris_2d, morris_3d);
    EXPECT_LT(morris_2d, 1e-6);
    EXPECT_LT(morris_3d, 1e-6);
}

// Kinetic energy plus the elastic energy of Eq. 8, sum m e(rho) with
// e(rho) = B / (gamma - 1) (rho / rho0)^(gamma - 1) / rho0 + B / rho, de/drho = p / rho^2.
double total_energy(const Simulation<2>& sim) {
    const ParticleGroup& f = sim.particles().fluid;
    const SolverConfig& c = sim.config();
    const double B = c.rest_density * c.sound_speed * c.sound_speed / c.gamma, rho0 = c.rest_density;
    const float *m = f.scalar_data("mass"), *rho = f.scalar_data("density");
    double e = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        const Vec<2> v = vector_at<2>(f, "velocity", i);
        const double r = rho[i];
        e += m[i] * (0.5 * double(dot(v, v)) + B / (c.gamma - 1) * std::pow(r / rho0, c.gamma - 1) / rho0 + B / r);
    }
    return e;
}

// A sine shear flow u = U sin(k y) in a periodic box, an inviscid steady solution, 1 m/s at
// c0 = 20 m/s, run for 1 000 steps (a quarter of a second) without viscosity: how much of its
// kinetic energy the numerics take. Returns the change of the total energy over the initial
// kinetic energy.
double shear_flow_energy_change(SolverConfig c) {
    c.viscosity = 0;
    const int n = 32;
    const double k = 2 * std::numbers::pi / (n * dp);
    Particles<2> p = box_of<2>(c, n, [&](const Vec<2>& x, Vec<2>& v, real&) { v[0] = real(std::sin(k * x[1])); });
    Simulation<2> sim(c, std::move(p), periodic_box<2>(n));
    const double e0 = total_energy(sim), kinetic0 = 0.25 * c.rest_density * (n * dp) * (n * dp);
    for (int s = 0; s < 1000; ++s) sim.step(1.0);
    return (total_energy(sim) - e0) / kinetic0;
}

// The modern terms (density diffusion, Wendland C2 at h = 2 dp, no artificial viscosity, no
// XSPH or MLS) keep the energy of the shear flow to 1 % (measured: 1e-6); the paper's
// artificial viscosity, which acts on every approaching pair, shearing ones too, takes a
// quarter of it in the same time (measured: -25 %), the paper's "syrup".
TEST(Conservation, ModernTermsKeepTheEnergyOfAnInviscidShearFlow) {
    SolverConfig modern = periodic_config();
    modern.artificial_viscosity = false;
    modern.xsph_epsilon = 0;
    modern.mls = false;
    modern.density_diffusion = DensityDiffusionChoice::fourtakas;
    modern.kernel = KernelChoice::wendland_c2;
    modern.h = double(real(2 * dp));
    const double modern_change = shear_flow_energy_change(modern), paper_change = shear_flow_energy_change(periodic_config());
    ::testing::Test::RecordProperty("modern_energy_change", std::to_string(modern_change));
    ::testing::Test::RecordProperty("paper_energy_change", std::to_string(paper_change));
    EXPECT_LT(std::abs(modern_change), 0.01);
    EXPECT_LT(paper_change, -0.1);
}

}  // namespace
}  // namespace sphcast
