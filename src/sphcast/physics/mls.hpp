#pragma once
// Moving-least-squares density re-initialisation, Eqs. 16-20 (Colagrossi & Landrini 2003),
// extended to 3D: the corrected kernel W^MLS_ij = (beta0 + beta . (x_i - x_j)) W_ij with
// beta = A^-1 e_1 and A = sum_j V_j W_ij Abar_ij reproduces linear density fields exactly.
// The sums run over the melt and the inlet set, particle i itself included.
#include <array>
#include <cmath>
#include <utility>

#include "sphcast/exec/loops.hpp"
#include "sphcast/physics/flow_fields.hpp"

namespace sphcast {

// Solves A x = e_1 for the (D+1)x(D+1) moment matrix by Gaussian elimination with partial
// pivoting; returns false where A is (near) singular, e.g. a particle with too few neighbours.
template <int N>
bool solve_moment_system(std::array<std::array<double, N>, N> A, std::array<double, N>& x) {
    std::array<double, N> b{};
    b[0] = 1;
    const double scale = std::abs(A[0][0]);
    for (int col = 0; col < N; ++col) {
        int pivot = col;
        for (int r = col + 1; r < N; ++r)
            if (std::abs(A[r][col]) > std::abs(A[pivot][col])) pivot = r;
        if (!(std::abs(A[pivot][col]) > 1e-6 * scale)) return false;
        std::swap(A[pivot], A[col]);
        std::swap(b[pivot], b[col]);
        for (int r = col + 1; r < N; ++r) {
            const double f = A[r][col] / A[col][col];
            for (int k = col; k < N; ++k) A[r][k] -= f * A[col][k];
            b[r] -= f * b[col];
        }
    }
    for (int r = N - 1; r >= 0; --r) {
        double s = b[r];
        for (int k = r + 1; k < N; ++k) s -= A[r][k] * x[k];
        x[r] = s / A[r][r];
    }
    return true;
}

// Eqs. 19-20: A += V_j W_ij Abar_ij, with the offsets scaled by 1/h to keep A well scaled.
struct MlsMoments {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_mass | reads_density;
    real inv_h = 1;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R vw = p.of(j.mass) / p.of(j.density) * p.w;
        std::array<R, D + 1> basis;
        basis[0] = R(1);
        for (int a = 0; a < D; ++a) basis[a + 1] = p.x_ij[a] * inv_h;
        for (int r = 0; r <= D; ++r)
            for (int c = r; c <= D; ++c) add_where(p.near, s.A[r][c], vw * basis[r] * basis[c]);
    }
};

// Eq. 16 with the corrected kernel of Eq. 17; beta = (1 / A_00, 0, ...) gives the
// Shepard-normalised sum, used where A is singular.
template <int D>
struct MlsDensity {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_mass;
    real inv_h = 1;
    std::array<real, D + 1> beta{};  // Eq. 18

    template <class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        R w_mls = beta[0];
        for (int a = 0; a < D; ++a) w_mls += beta[a + 1] * p.x_ij[a] * inv_h;  // Eq. 17
        add_where(p.near, s.rho, p.of(j.mass) * w_mls * p.w);
    }
};

// The MLS density of particle i at x_i, Eq. 16, over the given source groups.
template <int D, class Kernel, class... Sources>
real mls_density(std::size_t i, const Vec<D>& x_i, const Kernel& kernel, const Sources&... sources) {
    constexpr int N = D + 1;
    struct Moments { std::array<std::array<Pack, N>, N> A{}; } m;
    const MlsMoments moments{kernel.inv_h};
    (gather(m, i, x_i, kernel, sources, moments), ...);
    std::array<std::array<double, N>, N> A{};
    for (int r = 0; r < N; ++r)
        for (int c = r; c < N; ++c) A[r][c] = A[c][r] = double(total(m.A[r][c]));
    std::array<double, N> beta{};
    MlsDensity<D> density{kernel.inv_h};
    if (solve_moment_system<N>(A, beta))  // Eq. 18
        for (int k = 0; k < N; ++k) density.beta[k] = real(beta[k]);
    else
        density.beta[0] = real(1 / A[0][0]);
    struct Sum { Pack rho{}; } s;
    (gather(s, i, x_i, kernel, sources, density), ...);
    return total(s.rho);
}

}  // namespace sphcast
