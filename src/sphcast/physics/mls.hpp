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
// The MLS sums are carried in double, a lane at a time: in float a uniform block would no
// longer keep a uniform density (and a uniform flow its velocity).
struct MlsMoments {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_mass | reads_density;
    real inv_h = 1;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R volume = p.of(j.mass) / p.of(j.density);
        for_each_lane(p.near, [&](int l) {
            const double vw = double(lane(volume, l)) * lane(p.w, l);
            std::array<double, D + 1> basis{1.0};
            for (int a = 0; a < D; ++a) basis[a + 1] = lane(p.x_ij[a], l) * inv_h;
            for (int r = 0; r <= D; ++r)
                for (int c = r; c <= D; ++c) s.A[r][c] += vw * basis[r] * basis[c];
        });
    }
};

// Eq. 16 with the corrected kernel of Eq. 17; beta = (1 / A_00, 0, ...) gives the
// Shepard-normalised sum, used where A is singular.
template <int D>
struct MlsDensity {
    static constexpr bool needs_w = true;
    static constexpr unsigned reads = reads_mass;
    real inv_h = 1;
    std::array<double, D + 1> beta{};  // Eq. 18

    template <class R, class S>
    void pair(S& s, const Pair<D, R>& p, const FlowView<D>& j) const {
        const R mass = p.of(j.mass);
        for_each_lane(p.near, [&](int l) {
            double w_mls = beta[0];
            for (int a = 0; a < D; ++a) w_mls += beta[a + 1] * double(lane(p.x_ij[a], l) * inv_h);  // Eq. 17
            s.rho += double(lane(mass, l)) * w_mls * lane(p.w, l);
        });
    }
};

// The MLS density of particle i at x_i, Eq. 16, over the given source groups.
template <int D, class Kernel, class... Sources>
real mls_density(std::size_t i, const Vec<D>& x_i, const Kernel& kernel, const Sources&... sources) {
    constexpr int N = D + 1;
    struct Moments { std::array<std::array<double, N>, N> A{}; } m;
    const MlsMoments moments{kernel.inv_h};
    (gather(m, i, x_i, kernel, sources, moments), ...);
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < r; ++c) m.A[r][c] = m.A[c][r];
    MlsDensity<D> density{kernel.inv_h};
    if (!solve_moment_system<N>(m.A, density.beta)) {  // Eq. 18
        density.beta = {};
        density.beta[0] = 1 / m.A[0][0];
    }
    struct Sum { double rho = 0; } s;
    (gather(s, i, x_i, kernel, sources, density), ...);
    return real(s.rho);
}

}  // namespace sphcast
