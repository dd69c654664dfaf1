// Particle shifting (physics/particle_shifting.hpp) at a free surface: the surface rows of a
// lattice slab lack neighbours on one side, so their concentration gradient points out of the
// melt; shifted only along the surface the slab keeps its thickness, shifted in full it
// spreads. (The shift's effect on disorder and clumping is judged in the S-channel and jet
// runs of tests/validation.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

constexpr double dp = 0.01;
constexpr int columns = 24;

// The modern terms without viscosity or XSPH, so that nothing but the shift and the pressure
// moves the particles against each other.
SolverConfig shifting_config() {
    SolverConfig c;
    c.spacing = dp;
    c.h = double(real(1.3 * dp));
    c.sound_speed = 20;
    c.gravity = {0, 0, 0};
    c.density_diffusion = DensityDiffusionChoice::fourtakas;
    c.av_alpha = 0.02;
    c.xsph_epsilon = 0;
    c.mls = false;
    c.lj = {real(4), real(dp), 12, 4};
    c.shifting.enabled = true;
    return c;
}

// A lattice slab of `rows` rows of `columns` particles, periodic in x, with free surfaces
// above and below, moving along x at 1 m/s.
Simulation<2> slab(const SolverConfig& c, int rows) {
    Particles<2> p = make_particles<2>(c);
    const real m = real(c.rest_density * dp * dp);
    for (int r = 0; r < rows; ++r)
        for (int k = 0; k < columns; ++k)
            add_fluid_particle<2>(p, Vec<2>{real((k + 0.5) * dp), real((r + 0.5) * dp)}, Vec<2>{1, 0}, m, real(c.rest_density));
    Domain<2> d;
    d.periodic = {true, false};
    d.min = {0, -rows * dp};
    d.max = {columns * dp, 2 * rows * dp};
    return Simulation<2>(c, std::move(p), d);
}

// The thickness of a slab: the spread of its particles' heights (RMS about their mean),
// which a uniform slab of n rows has at n dp / sqrt(12).
double thickness(const Simulation<2>& sim) {
    const ParticleGroup& f = sim.particles().fluid;
    std::vector<double> x(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) x[i] = vector_at<2>(f, "position", i)[1];
    double mean = 0, sum2 = 0;
    for (double y : x) mean += y;
    mean /= double(x.size());
    for (double y : x) sum2 += (y - mean) * (y - mean);
    return std::sqrt(12 * sum2 / double(x.size())) / dp;
}

// 12 rows for 30 steps (8 ms). Measured: 11.958 dp before and after with the surface treated;
// shifted in full (surface threshold ~0) 13.17 dp, and unstable from step 46 on.
TEST(Shifting, KeepsAFreeSurfaceInPlace) {
    const int rows = 12, steps = 30;
    SolverConfig treated = shifting_config(), untreated = treated;
    untreated.shifting.surface_threshold = 1e-6;
    Simulation<2> a = slab(treated, rows), b = slab(untreated, rows);
    const double start = thickness(a);
    for (int s = 0; s < steps; ++s) {
        a.step(1.0);
        b.step(1.0);
    }
    const double kept = thickness(a), spread = thickness(b);
    std::printf("slab %.3f dp thick -> %.3f dp (surface treated), %.3f dp (not) after %d steps\n", start, kept, spread, steps);
    EXPECT_NEAR(kept, start, 0.01);
    EXPECT_GT(spread, start + 0.5);
}

}  // namespace
}  // namespace sphcast
