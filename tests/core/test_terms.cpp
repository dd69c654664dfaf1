// The physics terms one by one, against hand computation: Tait EOS (Eq. 8), Lennard-Jones
// wall force (Eq. 9), artificial viscosity (Eq. 7), continuity and pressure pair terms
// (Eqs. 5-6), XSPH (Eq. 21), time-step limits (Eqs. 14-15), the MLS density (Eqs. 16-20) and
// Morris' viscous term; XSPH, MLS and Morris' term also through the loop layer's gather over a
// cell grid.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "sphcast/core/particles.hpp"
#include "sphcast/exec/loops.hpp"
#include "sphcast/integrate/time_step.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/physics/artificial_viscosity.hpp"
#include "sphcast/physics/continuity.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/kernel.hpp"
#include "sphcast/physics/laminar_viscosity.hpp"
#include "sphcast/physics/lennard_jones.hpp"
#include "sphcast/physics/mls.hpp"
#include "sphcast/physics/momentum.hpp"
#include "sphcast/physics/xsph.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

// Float fields: a handful of roundings, each 6e-8 relative.
constexpr double float_tol = 1e-6;

// The pair functions and the kernel take their number type from their arguments (a float, or
// a SIMD pack in the passes), so every argument here is a float: an int would compute in int.

// ---------------------------------------------------------------- Tait EOS, Eq. 8

TEST(TermsEquationOfState, ZeroPressureAtRestDensityAndB) {
    const TaitEquationOfState eos(1000, 20);
    EXPECT_EQ(eos.tait_pressure(1000), 0.0f);
    EXPECT_NEAR(eos.B, 1000.0 * 20 * 20 / 7, float_tol * eos.B);
    EXPECT_EQ(eos.sound_speed(1000.0f), 20.0f);
}

TEST(TermsEquationOfState, OnePercentCompressionAndInverse) {
    const TaitEquationOfState eos(1000, 20);
    const double p = eos.B * (std::pow(1.01, 7) - 1);  // 7.2% of B
    EXPECT_NEAR(eos.tait_pressure(1010), p, float_tol * p);
    EXPECT_NEAR(eos.density_for_pressure(real(p)), 1010.0, float_tol * 1010);
    // Round trip over compression and expansion, including the tensile side.
    for (double x = 0.95; x <= 1.05; x += 0.005) {
        const real rho = real(1000 * x);
        EXPECT_NEAR(eos.density_for_pressure(eos.tait_pressure(rho)), rho, float_tol * rho) << "x = " << x;
    }
}

// c^2 must be dP/drho of Eq. 8, for gamma = 7 (multiplications) and another gamma (pow).
TEST(TermsEquationOfState, SoundSpeedIsSlopeOfPressure) {
    for (real gamma : {7.0f, 1.4f}) {
        const TaitEquationOfState eos(1000, 20, gamma);
        for (real rho : {980.0f, 1000.0f, 1030.0f}) {
            const real d = 2;
            const double slope = (double(eos.tait_pressure(rho + d)) - eos.tait_pressure(rho - d)) / (2 * d);
            const double c = eos.sound_speed(rho);
            // Central difference error (gamma-1)(gamma-2) (d/rho)^2 / 6 <= 2e-5; float rounding of P ~ 2e-5.
            EXPECT_NEAR(c * c, slope, 1e-4 * slope) << "gamma " << gamma << ", rho " << rho;
            EXPECT_NEAR(c, 20 * std::pow(rho / 1000.0, (gamma - 1) / 2.0), float_tol * c);
            EXPECT_NEAR(eos.tait_pressure(rho), eos.B * (std::pow(rho / 1000.0, double(gamma)) - 1), 2e-6 * eos.B);
        }
    }
}

// ---------------------------------------------------------------- Lennard-Jones, Eq. 9

const LennardJonesWall wall{4.0f, 0.002f, 12, 4};

TEST(TermsLennardJones, ZeroFromCutOffAndAtCoincidence) {
    const Vec<2> dir{{0.6f, 0.8f}};
    const real r0 = wall.r0;
    for (real r2 : {r0 * r0, std::nextafter(r0 * r0, 1.0f), 4 * r0 * r0, 0.0f}) {
        const Vec<2> f = lennard_jones_wall_force<2>(wall, dir * std::sqrt(r2), r2);
        EXPECT_EQ(f[0], 0.0f) << "r2 / r0^2 = " << r2 / (r0 * r0);
        EXPECT_EQ(f[1], 0.0f);
    }
}

TEST(TermsLennardJones, MatchesEquationAtHalfCutOff) {
    const Vec<3> x_ij{{0.0f, 0.6f * 0.001f, -0.8f * 0.001f}};  // r = 0.5 r0
    const real r2 = norm2(x_ij);
    const Vec<3> f = lennard_jones_wall_force<3>(wall, x_ij, r2);
    const double scale = 4.0 * (std::pow(2.0, 12) - std::pow(2.0, 4)) / (1e-3 * 1e-3);  // D (q^12 - q^4) / r^2
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(f[a], scale * x_ij[a], float_tol * scale * 1e-3);
}

TEST(TermsLennardJones, RepulsiveAlongPairVectorInsideCutOff) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(0, 2 * std::acos(-1.0));
    double previous = std::numeric_limits<double>::infinity();
    for (double s = 0.2; s < 0.999; s += 0.01) {  // r / r0 increasing: the force must weaken
        const double t = angle(rng);
        const Vec<2> x_ij{{real(s * wall.r0 * std::cos(t)), real(s * wall.r0 * std::sin(t))}};
        const Vec<2> f = lennard_jones_wall_force<2>(wall, x_ij, norm2(x_ij));
        const double along = dot(f, x_ij) / norm(x_ij);  // > 0: pushes i away from wall j
        const double across = f[0] * x_ij[1] - f[1] * x_ij[0];
        EXPECT_GT(along, 0) << "r / r0 = " << s;
        EXPECT_NEAR(across / norm(x_ij), 0.0, float_tol * along);
        EXPECT_LT(along, previous);
        previous = along;
    }
}

// ---------------------------------------------------------------- Eqs. 5-7

TEST(TermsArtificialViscosity, ApproachRateByHand) {
    const real h = 0.01f;
    const Vec<2> x_ij{{0.006f, 0.008f}}, v_ij{{-1.0f, 0.5f}};
    const double expected = 0.01 * (-0.006 + 0.004) / (1e-4 + 0.01 * 1e-4);  // h v.x / (r^2 + 0.01 h^2)
    EXPECT_NEAR(approach_rate<2>(h, v_ij, x_ij, norm2(x_ij)), expected, float_tol * std::abs(expected));
}

TEST(TermsArtificialViscosity, ZeroWhenSeparatingFormulaWhenApproaching) {
    const real c = 20, rho = 1000, alpha = 0.1f, beta = 0.2f;
    for (real phi : {0.0f, 1e-6f, 0.5f, 30.0f}) EXPECT_EQ(monaghan_artificial_viscosity(phi, c, rho, alpha, beta), 0.0f);
    for (real phi : {-1e-3f, -0.5f, -30.0f}) {
        const double expected = (-alpha * c * double(phi) + beta * double(phi) * phi) / rho;
        const real pi = monaghan_artificial_viscosity(phi, c, rho, alpha, beta);
        EXPECT_GT(pi, 0);
        EXPECT_NEAR(pi, expected, float_tol * expected) << "phi = " << phi;
    }
    EXPECT_NEAR(monaghan_artificial_viscosity(-0.5f, c, rho, alpha, beta), 1.05e-3, float_tol * 1.05e-3);
}

// An approaching pair compresses (Eq. 5) and, through Eq. 6, i and j exchange equal and
// opposite momentum: m_i a_i(j) = -m_j a_j(i).
TEST(TermsPairTerms, ContinuityCompressesAndPressureConservesMomentum) {
    const CubicSplineKernel<2> w(0.013f);
    const Vec<2> x_ij{{0.008f, -0.004f}}, v_ij{{-0.3f, 0.1f}};  // v_ij . x_ij < 0
    const real r = norm(x_ij);
    const Vec<2> grad_i = w.gradient(x_ij, r), grad_j = w.gradient(-x_ij, r);
    const real m_i = 0.1f, m_j = 0.13f;
    const real drho = continuity_density_rate<2>(m_j, v_ij, grad_i);
    EXPECT_GT(drho, 0);
    EXPECT_NEAR(drho, m_j * (double(v_ij[0]) * grad_i[0] + double(v_ij[1]) * grad_i[1]), float_tol * drho);

    const real P_i = 3e4f / (1000 * 1000), P_j = 1e4f / (990 * 990), Pi = 2e-3f;
    const Vec<2> a_i = pressure_acceleration<2>(m_j, P_i, P_j, Pi, grad_i);
    const Vec<2> a_j = pressure_acceleration<2>(m_i, P_j, P_i, Pi, grad_j);
    EXPECT_GT(dot(a_i, x_ij), 0);  // positive pressure pushes i away from j
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(m_i * a_i[a], -m_j * a_j[a], float_tol * std::abs(m_i * a_i[a]));
}

// ---------------------------------------------------------------- XSPH, Eq. 21

TEST(TermsXsph, PairTermPointsToNeighbourVelocity) {
    const Vec<2> v_ji{{-2.0f, 0.5f}};
    const Vec<2> dx = xsph_correction<2>(0.3f, 0.004f, 1000.0f, v_ji, 50.0f);
    const double scale = 0.3 * 0.004 * 50 / 1000;
    EXPECT_NEAR(dx[0], scale * -2.0, float_tol * scale);
    EXPECT_NEAR(dx[1], scale * 0.5, float_tol * scale);
}

// A solver configuration for particles of spacing dp with h = 1.3 dp, the paper's ratio.
SolverConfig config_for(double dp) {
    SolverConfig c;
    c.spacing = dp;
    c.h = 1.3 * dp;
    c.rest_density = 1000;
    c.sound_speed = 10;
    return c;
}

using FluidSource = Source<2, CellGrid<2>, FlowView<2>>;

// Through the loop layer: a particle moving at +x past one at rest is slowed by XSPH and
// the resting one dragged along, by eps m W / rho each. gather() runs the Xsph term over the
// neighbours the grid hands out, i itself left out (self), as the melt's first pass does.
TEST(TermsXsph, GatherPassSmoothsTowardsNeighbour) {
    const real dp = 0.01f, rho0 = 1000, m = rho0 * dp * dp;
    SolverConfig c = config_for(dp);
    c.xsph_epsilon = 0.3;
    const CubicSplineKernel<2> kernel(real(c.h));
    Particles<2> p = make_particles<2>(c);
    add_fluid_particle<2>(p, Vec<2>{{0, 0}}, Vec<2>{{1, 0}}, m, rho0);
    add_fluid_particle<2>(p, Vec<2>{{dp, 0}}, Vec<2>{}, m, rho0);
    CellGrid<2> grid;
    grid.build(p.fluid, kernel.support(), Domain<2>{});
    const FlowView<2> view = flow_view<2>(p.fluid);
    const std::uint32_t* id = integer_field<std::uint32_t>(p.fluid, "id");
    const Xsph xsph{real(c.xsph_epsilon)};
    const double expected = 0.3 * m * kernel.value(dp) / rho0;
    for (std::size_t k = 0; k < 2; ++k) {
        struct Sums {
            Vec<2, Pack> v_i;
            Pack rho_i;
            Vec<2, Pack> xsph{};
        } s;
        s.v_i = broadcast<Pack>(view.velocity[k]);
        s.rho_i = view.density[k];
        gather(s, k, view.position[k], kernel, FluidSource{grid, view.position, view, true}, xsph);
        const double sign = id[k] == 0 ? -1 : 1;
        EXPECT_NEAR(total(s.xsph[0]), sign * expected, float_tol * expected) << "id " << id[k];
        EXPECT_EQ(total(s.xsph[1]), 0.0f);
    }
}

// ---------------------------------------------------------------- Morris' viscous term

// On a lattice of n^D particles moving with v_x = y^2 (+ z^2), nabla^2 v_x = 2 (D - 1): Morris'
// term at the centre particle, whose support is full, gives (mu / rho0) times that, v_y = v_z = 0.
// Returns its relative error in x.
template <int D, class Kernel>
double laminar_viscosity_error(double h_over_dp) {
    const real dp = 0.01f, rho0 = 1000, mu = 1e-3f;
    SolverConfig c = config_for(dp);
    c.h = h_over_dp * dp;
    const Kernel kernel(real(c.h));
    Particles<D> p = make_particles<D>(c);
    const int n = 11, mid = n / 2;  // 5 dp on each side: beyond Wendland C2's 4 dp at h = 2 dp
    std::array<int, D> k{};
    while (true) {
        Vec<D> x, v;
        for (int a = 0; a < D; ++a) x[a] = real((k[a] - mid) * dp);
        for (int a = 1; a < D; ++a) v[0] += x[a] * x[a];
        add_fluid_particle<D>(p, x, v, real(rho0 * std::pow(dp, D)), rho0);
        int a = 0;
        while (a < D && ++k[a] == n) k[a++] = 0;
        if (a == D) break;
    }
    CellGrid<D> grid;
    grid.build(p.fluid, kernel.support(), Domain<D>{});
    const FlowView<D> view = flow_view<D>(p.fluid);
    std::size_t centre = 0;
    while (norm(view.position[centre]) > real(0.1) * dp) ++centre;
    struct Sums {
        Vec<D, Pack> v_i;
        Pack rho_i, mu_i;
        Vec<D, Pack> acceleration{};
    } s;
    s.v_i = broadcast<Pack>(view.velocity[centre]);
    s.rho_i = rho0;
    s.mu_i = mu;
    gather(s, centre, view.position[centre], kernel, Source<D, CellGrid<D>, FlowView<D>>{grid, view.position, view, true},
           LaminarViscosity<false>{mu, real(0.01 * c.h * c.h)});
    const double expected = mu / rho0 * 2 * (D - 1);
    for (int a = 1; a < D; ++a) EXPECT_NEAR(total(s.acceleration[a]), 0, 1e-4 * expected);
    return total(s.acceleration[0]) / expected - 1;
}

// Measured: cubic spline at h = 1.3 dp -0.02 % (2D), -1.5 % (3D); Wendland C2 at 2 dp -1.5 %,
// -1.1 % (Brookshaw's Laplacian on a lattice; eta^2 = 0.01 h^2 takes up to 1.7 % off the
// nearest neighbours' share).
TEST(TermsLaminarViscosity, LaplacianOfAQuadraticShearFlow) {
    const double c2 = laminar_viscosity_error<2, CubicSplineKernel<2>>(1.3), c3 = laminar_viscosity_error<3, CubicSplineKernel<3>>(1.3);
    const double w2 = laminar_viscosity_error<2, WendlandC2Kernel<2>>(2.0), w3 = laminar_viscosity_error<3, WendlandC2Kernel<3>>(2.0);
    std::printf("cubic 2D %+.3f %%, 3D %+.3f %%; Wendland C2 2D %+.3f %%, 3D %+.3f %%\n", 100 * c2, 100 * c3, 100 * w2, 100 * w3);
    for (const double e : {c2, c3, w2, w3}) EXPECT_LT(std::abs(e), 0.02);
}

// ---------------------------------------------------------------- time step, Eqs. 14-15

TEST(TermsTimeStep, LimitsByHand) {
    // h / (c + 0.6 (alpha c + beta phi)) = 0.01 / (10 + 0.6 (5 + 5)) = 0.01 / 16.
    EXPECT_DOUBLE_EQ(courant_time_step(0.01, 10, 0.5, 1, 5), 6.25e-4);
    EXPECT_DOUBLE_EQ(courant_time_step(0.01, 10, 0, 0, 5), 1e-3);  // no viscosity: h / c
    EXPECT_DOUBLE_EQ(force_time_step(0.01, 4), 0.05);               // sqrt(h / |f|)
    EXPECT_EQ(force_time_step(0.01, 0), std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(viscous_time_step(0.01, 1e-6), 100);           // h^2 / nu
    EXPECT_EQ(viscous_time_step(0.01, 0), std::numeric_limits<double>::infinity());
}

TEST(TermsTimeStep, CombinedTakesSmallestScaledLimit) {
    const TimeStepFactors k{0.4, 0.25, 0.125, 1.0};
    EXPECT_DOUBLE_EQ(combined_time_step(k, 6.25e-4, 0.05, 100), 2.5e-4);  // Courant: 0.4 * 6.25e-4
    EXPECT_DOUBLE_EQ(combined_time_step(k, 6.25e-4, 1e-4, 100), 2.5e-5);  // force: 0.25 * 1e-4
    EXPECT_DOUBLE_EQ(combined_time_step(k, 6.25e-4, 0.05, 1e-3), 1.25e-4);  // viscous: 0.125 * 1e-3
    EXPECT_DOUBLE_EQ(combined_time_step(k, 10, 1e3, std::numeric_limits<double>::infinity()), 1.0);  // cap
}

// ---------------------------------------------------------------- MLS, Eqs. 16-20

// A block of n^D particles of spacing dp whose density field is linear,
// rho = rho0 (1 + 0.01 x / L), with m_j = rho(x_j) dp^D so that V_j = dp^D.
template <int D>
struct LinearDensityBlock {
    static constexpr double rho0 = 1000, dp = 0.01;
    int n;
    double length;
    CubicSplineKernel<D> kernel{real(1.3 * dp)};
    Particles<D> p = make_particles<D>(config_for(dp));
    CellGrid<D> grid;
    FlowView<D> view;

    explicit LinearDensityBlock(int n_) : n(n_), length((n_ - 1) * dp) {
        std::array<int, D> k{};
        while (true) {
            Vec<D> x;
            for (int a = 0; a < D; ++a) x[a] = real(k[a] * dp);
            const double rho = field(x);
            add_fluid_particle<D>(p, x, Vec<D>{}, real(rho * std::pow(dp, D)), real(rho));
            int a = 0;
            while (a < D && ++k[a] == n) k[a++] = 0;
            if (a == D) break;
        }
        grid.build(p.fluid, kernel.support(), Domain<D>{});
        view = flow_view<D>(p.fluid);
    }

    std::size_t size() const { return view.size; }
    std::uint32_t id(std::size_t i) const { return integer_field<std::uint32_t>(p.fluid, "id")[i]; }
    double field(const Vec<D>& x) const { return rho0 * (1 + 0.01 * x[0] / length); }

    // Eq. 16 through the loop layer, the melt as its only source, i itself included.
    double mls(std::size_t i) const {
        return mls_density<D>(i, view.position[i], kernel, Source<D, CellGrid<D>, FlowView<D>>{grid, view.position, view, false});
    }

    double shepard(std::size_t i) const {
        double num = 0, den = 0;
        grid.for_each_neighbour(view.position, view.position[i], [&](std::size_t j, const Vec<D>&, real r2) {
            const double w = kernel.value(std::sqrt(r2));
            num += view.mass[j] * w;
            den += double(view.mass[j] / view.density[j]) * w;
        });
        return num / den;
    }

    // Lattice index of particle i along axis a (positions are exact multiples of dp).
    int index(std::size_t i, int a) const { return int(std::lround(view.position[i][a] / dp)); }
    bool interior(std::size_t i) const {
        for (int a = 0; a < D; ++a)
            if (index(i, a) < 3 || index(i, a) > n - 4) return false;  // 3 dp > 2h
        return true;
    }
};

// MLS is exact for every particle, surface and corners included; Shepard only where the
// support is full. At the x = 0 face the neighbours all lie at larger x, where rho is
// larger, so Shepard overestimates (and underestimates at x = L).
template <int D>
void expect_linear_density_reproduced(int n) {
    const LinearDensityBlock<D> b(n);
    int surface = 0, interior = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        const double exact = b.field(b.view.position[i]);
        EXPECT_NEAR(b.mls(i), exact, 1e-5 * exact) << "particle id " << b.id(i);
        const double shepard_error = b.shepard(i) / exact - 1;
        const int ix = b.index(i, 0);
        if (b.interior(i)) {
            ++interior;
            EXPECT_NEAR(shepard_error, 0, 1e-6);
        } else if (ix == 0 || ix == n - 1) {
            ++surface;
            // Measured >= 2.5e-4 (2D) and 3.8e-4 (3D): ten times the tolerance MLS meets.
            EXPECT_GT(ix == 0 ? shepard_error : -shepard_error, 1e-4) << "Shepard at the x = " << ix << " face";
        }
    }
    EXPECT_GT(interior, 0);
    EXPECT_EQ(surface, 2 * int(std::pow(n, D - 1)));
}

TEST(TermsMls, LinearDensityExactInsideAndAtSurface2D) { expect_linear_density_reproduced<2>(14); }
TEST(TermsMls, LinearDensityExactInsideAndAtSurface3D) { expect_linear_density_reproduced<3>(9); }

// Without enough neighbours to span the linear basis, A of Eq. 19 is singular and the
// density falls back to the Shepard sum, finite and equal to it.
TEST(TermsMls, TooFewNeighboursFallsBackToShepard) {
    const CubicSplineKernel<2> kernel(0.013f);
    CellGrid<2> grid;
    Particles<2> lone = make_particles<2>(config_for(0.01));
    add_fluid_particle<2>(lone, Vec<2>{{0.5f, 0.5f}}, Vec<2>{}, 0.1f, 1003.0f);
    grid.build(lone.fluid, kernel.support(), Domain<2>{});
    const FlowView<2> one = flow_view<2>(lone.fluid);
    EXPECT_NEAR(mls_density<2>(0, one.position[0], kernel, FluidSource{grid, one.position, one, false}), 1003.0,
                float_tol * 1003);  // m W(0) / (V W(0))

    Particles<2> line = make_particles<2>(config_for(0.01));  // collinear: no information along y
    add_fluid_particle<2>(line, Vec<2>{{0, 0}}, Vec<2>{}, 0.1f, 1000.0f);
    add_fluid_particle<2>(line, Vec<2>{{0.01f, 0}}, Vec<2>{}, 0.12f, 1010.0f);
    grid.build(line.fluid, kernel.support(), Domain<2>{});
    const FlowView<2> two = flow_view<2>(line.fluid);
    const double w0 = kernel.value(0.0f), w1 = kernel.value(0.01f);
    for (std::size_t i = 0; i < 2; ++i) {
        const std::size_t j = 1 - i;
        const double expected = (two.mass[i] * w0 + two.mass[j] * w1) /
                                (double(two.mass[i] / two.density[i]) * w0 + double(two.mass[j] / two.density[j]) * w1);
        const real rho = mls_density<2>(i, two.position[i], kernel, FluidSource{grid, two.position, two, false});
        ASSERT_TRUE(std::isfinite(rho));
        EXPECT_NEAR(rho, expected, float_tol * expected);
    }
}

}  // namespace
}  // namespace sphcast
