#pragma once
// Moving-least-squares density re-initialisation, Eqs. 16-20 (Colagrossi & Landrini 2003),
// extended to 3D: the corrected kernel W^MLS_ij = (beta0 + beta . (x_i - x_j)) W_ij with
// beta = A^-1 e_1 and A = sum_j V_j W_ij Abar_ij reproduces linear density fields exactly.
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "sphcast/core/vec.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/particles/particle_set.hpp"
#include "sphcast/physics/kernel.hpp"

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

// MLS density of particle i, Eq. 16, falling back to the Shepard-normalised sum where the
// moment matrix of Eqs. 19-20 is singular. Offsets are scaled by 1/h to keep A well scaled.
template <int D>
real mls_density(const ParticleSet<D>& p, const CellGrid<D>& grid, const CubicSplineKernel<D>& kernel, std::size_t i) {
    constexpr int N = D + 1;
    std::array<std::array<double, N>, N> A{};
    grid.for_each_neighbour(p, i, [&](std::size_t j, const Vec<D>& x_ij, real r2) {
        if (!takes_part_in_density(p.kind[j])) return;
        const double vw = double(p.mass[j] / p.density[j]) * kernel.value(std::sqrt(r2));
        std::array<double, N> basis{1.0};
        for (int a = 0; a < D; ++a) basis[a + 1] = x_ij[a] * kernel.inv_h;
        for (int r = 0; r < N; ++r)
            for (int c = 0; c < N; ++c) A[r][c] += vw * basis[r] * basis[c];  // Eqs. 19-20
    });
    std::array<double, N> beta{};
    const bool corrected = solve_moment_system<N>(A, beta);  // Eq. 18
    double rho = 0;
    grid.for_each_neighbour(p, i, [&](std::size_t j, const Vec<D>& x_ij, real r2) {
        if (!takes_part_in_density(p.kind[j])) return;
        const double w = kernel.value(std::sqrt(r2));
        double w_mls = beta[0];  // Eq. 17
        for (int a = 0; a < D; ++a) w_mls += beta[a + 1] * x_ij[a] * kernel.inv_h;
        rho += double(p.mass[j]) * (corrected ? w_mls * w : w / A[0][0]);
    });
    return real(rho);
}

// Re-initialises the density of every fluid particle (Eq. 16) into `out`; the others keep theirs.
template <int D>
void mls_density_reinitialisation(const ParticleSet<D>& p, const CellGrid<D>& grid,
                                  const CubicSplineKernel<D>& kernel, std::vector<real>& out) {
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
    out.resize(p.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        out[i] = is_fluid(p.kind[i]) ? mls_density(p, grid, kernel, std::size_t(i)) : p.density[i];
}

}  // namespace sphcast
