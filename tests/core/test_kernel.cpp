// Cubic spline kernel, Eq. 4: normalisation (continuous and on the particle lattice),
// gradient antisymmetry and consistency with value(), compact support, continuity at R = 1.
// value() and dwdr_over_r() take their number type from the argument (a float or a SIMD
// pack), so every argument here is a real: value(0) would compute in int.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "sphcast/physics/kernel.hpp"

namespace sphcast {
namespace {

// Midpoint rule over the cube [-2h, 2h]^D with n cells per axis; W is C2 with compact
// support, so the error is O((4h/n)^2) and far below the 1e-3 the tests ask for.
template <int D>
double integral_over_space(const CubicSplineKernel<D>& w, int n) {
    const double step = 2.0 * w.support() / n;
    const double cell = std::pow(step, D);
    std::array<int, D> k{};
    double sum = 0;
    while (true) {
        double r2 = 0;
        for (int a = 0; a < D; ++a) {
            const double x = -w.support() + (k[a] + 0.5) * step;
            r2 += x * x;
        }
        sum += w.value(real(std::sqrt(r2))) * cell;
        int a = 0;
        while (a < D && ++k[a] == n) k[a++] = 0;
        if (a == D) return sum;
    }
}

// sum_j V_j W_ij over the square/cubic lattice of spacing dp around a node, V_j = dp^D.
template <int D>
double lattice_sum(const CubicSplineKernel<D>& w, double dp) {
    constexpr int reach = 3;  // 3 dp > 2h = 2.6 dp
    std::array<int, D> k{};
    k.fill(-reach);
    double sum = 0;
    while (true) {
        double r2 = 0;
        for (int a = 0; a < D; ++a) r2 += (k[a] * dp) * (k[a] * dp);
        sum += std::pow(dp, D) * w.value(real(std::sqrt(r2)));
        int a = 0;
        while (a < D && ++k[a] > reach) k[a++] = -reach;
        if (a == D) return sum;
    }
}

template <int D>
Vec<D> random_offset(std::mt19937& rng, double max_r) {
    std::uniform_real_distribution<double> u(-max_r, max_r);
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = real(u(rng));
    return x;
}

template <int D>
void expect_unit_integral(real h) {
    const CubicSplineKernel<D> w(h);
    EXPECT_NEAR(integral_over_space(w, D == 2 ? 800 : 160), 1.0, 1e-3) << "D = " << D << ", h = " << h;
}

TEST(KernelNormalisation, IntegralOverPlaneIsOne) {
    expect_unit_integral<2>(1.0f);
    expect_unit_integral<2>(0.0026f);  // the dam-break smoothing length: alpha_2 scales as 1/h^2
}

TEST(KernelNormalisation, IntegralOverSpaceIsOne) {
    expect_unit_integral<3>(1.0f);
    expect_unit_integral<3>(0.0026f);
}

// A particle lattice with h = 1.3 dp samples W finely enough that the discrete sum is the
// integral to within 1% (2D: 1 - 5e-5, 3D: 1 - 2.7e-3 for this kernel).
TEST(KernelNormalisation, LatticeSumIsOneForDefaultSmoothingRatio) {
    const double dp = 0.002;
    EXPECT_NEAR(lattice_sum(CubicSplineKernel<2>(real(1.3 * dp)), dp), 1.0, 1e-2);
    EXPECT_NEAR(lattice_sum(CubicSplineKernel<3>(real(1.3 * dp)), dp), 1.0, 1e-2);
}

template <int D>
void expect_antisymmetric_gradient() {
    const CubicSplineKernel<D> w(0.5f);
    std::mt19937 rng(7);
    for (int s = 0; s < 200; ++s) {
        const Vec<D> x_ij = random_offset<D>(rng, 0.6);
        const real r = norm(x_ij);
        const Vec<D> gi = w.gradient(x_ij, r), gj = w.gradient(-x_ij, r);
        for (int a = 0; a < D; ++a) EXPECT_EQ(gi[a], -gj[a]);  // exact: one scalar times +-x
        if (r < w.support()) {
            EXPECT_LT(dot(gi, x_ij), 0) << "W must decrease outwards at r = " << r;
        }
    }
}

TEST(KernelGradient, IsExactlyAntisymmetric) {
    expect_antisymmetric_gradient<2>();
    expect_antisymmetric_gradient<3>();
}

// grad_i W(|x_i - x_j|) against central differences of value() in each component of x_i.
// W is piecewise cubic in r, so away from r = 0, h, 2h the truncation error is
// e^2/6 |W'''| <= 1e-4 alpha / h and float rounding adds ~1e-7 alpha / e.
template <int D>
void expect_gradient_matches_finite_difference() {
    const real h = 1;
    const CubicSplineKernel<D> w(h);
    const double e = 1e-2;
    std::mt19937 rng(11);
    int checked = 0;
    while (checked < 200) {
        const Vec<D> x_ij = random_offset<D>(rng, 2.1);
        const double r = norm(x_ij);
        const bool near_knot = std::abs(r - 1) < 2 * e || std::abs(r - 2) < 2 * e || r < 0.1;
        if (near_knot || r > 2.1) continue;
        ++checked;
        const Vec<D> g = w.gradient(x_ij, real(r));
        for (int a = 0; a < D; ++a) {
            const Vec<D> step = Vec<D>::unit(a) * real(e);
            const double fd = (double(w.value(norm(x_ij + step))) - w.value(norm(x_ij - step))) / (2 * e);
            EXPECT_NEAR(g[a], fd, 2e-4 * w.alpha) << "r = " << r << ", axis " << a;
        }
    }
}

TEST(KernelGradient, MatchesFiniteDifferenceOfValue) {
    expect_gradient_matches_finite_difference<2>();
    expect_gradient_matches_finite_difference<3>();
}

// Zero from one ulp past 2h on (R = r * inv_h is rounded, so at r = 2h exactly R may come
// out a hair below 2: there W must be negligible, 1e-12 of its peak, not necessarily 0).
template <int D>
void expect_compact_support() {
    for (real h : {0.013f, 0.0026f, 1.0f, 0.7f}) {
        const CubicSplineKernel<D> w(h);
        const real edge = w.support();
        EXPECT_EQ(edge, 2 * h);
        EXPECT_GT(w.value(std::nextafter(edge, 0.0f)), 0.0f);  // the support reaches 2h
        EXPECT_LE(w.value(edge), 1e-12 * w.value(real(0)));
        EXPECT_LE(-w.dwdr_over_r(edge) * edge, 1e-12 * w.alpha / h);
        for (real r : {std::nextafter(edge, 10.0f), real(2.0 + 1e-6) * h, real(2.5) * h, real(100) * h}) {
            EXPECT_EQ(w.value(r), 0.0f) << "h = " << h << ", r / h = " << r / h;
            EXPECT_EQ(w.dwdr_over_r(r), 0.0f) << "h = " << h << ", r / h = " << r / h;
            const Vec<D> g = w.gradient(Vec<D>::unit(D - 1) * r, r);
            for (int a = 0; a < D; ++a) EXPECT_EQ(g[a], 0.0f);
        }
    }
}

TEST(KernelSupport, ValueAndGradientVanishFromTwoH) {
    expect_compact_support<2>();
    expect_compact_support<3>();
}

// Both branches of Eq. 4 give alpha/6 at R = 1 and dW/dr = -alpha/(2h) there, so W is C1.
template <int D>
void expect_continuous_at_r_equals_h() {
    const real h = 0.7f;
    const CubicSplineKernel<D> w(h);
    const real below = std::nextafter(h, 0.0f), above = std::nextafter(h, 1.0f);
    const real tol = 1e-6f * w.alpha;
    EXPECT_NEAR(w.value(h), w.alpha / 6, tol);
    EXPECT_NEAR(w.value(below), w.alpha / 6, tol);
    EXPECT_NEAR(w.value(above), w.alpha / 6, tol);
    const real slope = -w.alpha / (2 * h);
    EXPECT_NEAR(w.dwdr_over_r(below) * below, slope, tol / h);
    EXPECT_NEAR(w.dwdr_over_r(above) * above, slope, tol / h);
    // And the peak: W(0) = 2 alpha / 3 with a finite dW/dr / r, so self terms are safe.
    EXPECT_NEAR(w.value(real(0)), 2 * w.alpha / 3, tol);
    EXPECT_NEAR(w.dwdr_over_r(real(0)), -2 * w.alpha / (h * h), tol / (h * h));
}

TEST(KernelContinuity, ValueAndSlopeContinuousAtROne) {
    expect_continuous_at_r_equals_h<2>();
    expect_continuous_at_r_equals_h<3>();
}

}  // namespace
}  // namespace sphcast
