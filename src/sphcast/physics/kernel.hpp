#pragma once
// The smoothing kernels. A kernel is a type with value(r), dwdr_over_r(r), support(), h and
// inv_h: the passes take it as a template parameter, so a further kernel is one more type
// like these, an entry in KernelChoice and a line in make_scheme. R is a float or a SIMD pack
// (core/simd.hpp).

// Cubic spline kernel of Monaghan, Eq. 4, with support 2h.
#include <numbers>

#include "sphcast/core/simd.hpp"
#include "sphcast/core/vec.hpp"

namespace sphcast {

template <int D>
struct CubicSplineKernel {
    static constexpr const char* name = "cubic spline (Eq. 4)";
    real h = 1;
    real inv_h = 1;
    real alpha = 1;  // alpha_d of Eq. 4

    CubicSplineKernel() = default;
    explicit CubicSplineKernel(real smoothing_length)
        : h(smoothing_length), inv_h(real(1) / smoothing_length) {
        const double pi = std::numbers::pi, hd = smoothing_length;
        if constexpr (D == 1) alpha = real(1.0 / hd);
        if constexpr (D == 2) alpha = real(15.0 / (7.0 * pi * hd * hd));
        if constexpr (D == 3) alpha = real(3.0 / (2.0 * pi * hd * hd * hd));
    }

    real support() const { return 2 * h; }

    // W(R, h) with R = r / h, Eq. 4. Zero from r = 2h on, tested on r: inv_h is rounded, so R
    // can fall just short of 2.
    template <Lane R = real>
    R value(R r) const {
        const R q = r * inv_h;
        const R s = 2 - q;
        const R outer = alpha * s * s * s * real(1.0 / 6.0);
        const R inner = alpha * (real(2.0 / 3.0) - q * q + real(0.5) * q * q * q);
        return select(r >= 2 * h, R(0), select(q >= 1, outer, inner));
    }

    // dW/dr divided by r, so that grad_i W_ij = x_ij * dwdr_over_r(r) with x_ij = x_i - x_j.
    template <Lane R = real>
    R dwdr_over_r(R r) const {
        const R q = r * inv_h;
        const real scale = alpha * inv_h * inv_h;  // d/dr = (1/h) d/dR, and divide by r = R h
        const R s = 2 - q;
        const R outer = -real(0.5) * s * s * scale / q;
        const R inner = (-2 + real(1.5) * q) * scale;
        return select(r >= 2 * h, R(0), select(q >= 1, outer, inner));
    }

    template <Lane R = real>
    Vec<D, R> gradient(const Vec<D, R>& x_ij, R r) const { return x_ij * dwdr_over_r(r); }
};

// Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support 2h, q = r / h:
// W = alpha_d (1 - q/2)^4 (2q + 1), alpha_d = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D.
// Positive Fourier transform: no pairing instability at large neighbour counts, so it pairs
// with h = 1.5-2 dp (SPHinXsys and DualSPHysics use it by default).
template <int D>
struct WendlandC2Kernel {
    static constexpr const char* name = "Wendland C2";
    real h = 1;
    real inv_h = 1;
    real alpha = 1;

    WendlandC2Kernel() = default;
    explicit WendlandC2Kernel(real smoothing_length) : h(smoothing_length), inv_h(real(1) / smoothing_length) {
        static_assert(D == 2 || D == 3, "Wendland C2 is normalised here for 2D and 3D");
        const double pi = std::numbers::pi, hd = smoothing_length;
        if constexpr (D == 2) alpha = real(7.0 / (4.0 * pi * hd * hd));
        if constexpr (D == 3) alpha = real(21.0 / (16.0 * pi * hd * hd * hd));
    }

    real support() const { return 2 * h; }

    template <Lane R = real>
    R value(R r) const {
        const R q = r * inv_h;
        const R s = 1 - real(0.5) * q;
        const R s2 = s * s;
        return select(r >= 2 * h, R(0), alpha * s2 * s2 * (2 * q + 1));
    }

    // dW/dr / r = -5 alpha (1 - q/2)^3 / h^2: finite at r = 0, no division.
    template <Lane R = real>
    R dwdr_over_r(R r) const {
        const R s = 1 - real(0.5) * r * inv_h;
        return select(r >= 2 * h, R(0), (-5 * alpha * inv_h * inv_h) * s * s * s);
    }

    template <Lane R = real>
    Vec<D, R> gradient(const Vec<D, R>& x_ij, R r) const { return x_ij * dwdr_over_r(r); }
};

}  // namespace sphcast
