#pragma once
// Cubic spline kernel of Monaghan, Eq. 4, with support 2h.
#include <numbers>

#include "sphcast/core/vec.hpp"

namespace sphcast {

template <int D>
struct CubicSplineKernel {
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

    // W(R, h) with R = r / h, Eq. 4.
    real value(real r) const {
        if (r >= 2 * h) return 0;  // tested on r: inv_h is rounded, so R can fall just short of 2
        const real R = r * inv_h;
        if (R >= 1) { const real s = 2 - R; return alpha * s * s * s * real(1.0 / 6.0); }
        return alpha * (real(2.0 / 3.0) - R * R + real(0.5) * R * R * R);
    }

    // dW/dr divided by r, so that grad_i W_ij = x_ij * dwdr_over_r(r) with x_ij = x_i - x_j.
    real dwdr_over_r(real r) const {
        if (r >= 2 * h) return 0;
        const real R = r * inv_h;
        const real scale = alpha * inv_h * inv_h;  // d/dr = (1/h) d/dR, and divide by r = R h
        if (R >= 1) { const real s = 2 - R; return -real(0.5) * s * s * scale / R; }
        return (-2 + real(1.5) * R) * scale;
    }

    Vec<D> gradient(const Vec<D>& x_ij, real r) const { return x_ij * dwdr_over_r(r); }
};

}  // namespace sphcast
