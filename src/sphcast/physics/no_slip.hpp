#pragma once
// No-slip walls by velocity extrapolation (after Morris, Fox & Zhu 1997): each wall particle
// carries the fluid velocity continued linearly through zero at the wall surface,
//   v_w = -sum_j W_wj (d_w / d_j) v_j / sum_j W_wj   over fluid neighbours j,
// where d_w is the wall particle's depth behind the surface and d_j the fluid particle's
// distance in front of it. The strain rate of Eq. 6 then sees a smooth velocity field across
// the wall instead of a kink, so the wall stress is right. Walls here are at rest.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/particles/particle_set.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {

// Wall particles deeper than the kernel support from any fluid (weight 0 in the first pass)
// continue the profile of the shallower wall particles that did see fluid:
//   v_w = sum_k W_wk (d_w / d_k) v_k / sum_k W_wk.
// min_distance bounds d_j from below, so a fluid particle pressed against the wall does not
// give an unbounded ratio d_w / d_j.
template <int D>
void no_slip_wall_velocities(ParticleSet<D>& p, const CellGrid<D>& grid, const CubicSplineKernel<D>& kernel,
                             real min_distance, std::vector<char>& sees_fluid) {
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
    sees_fluid.assign(p.size(), 0);
    // Extrapolates from the neighbours that visit(w, add) passes to add, at distance front(j)
    // in front of the surface.
    auto extrapolate = [&](std::size_t w, auto&& visit, auto&& front) {
        const real d_w = p.wall_depth[w];
        Vec<D> sum{};
        real weight = 0;
        visit(w, [&](std::size_t j, const Vec<D>& x_wj, real r2) {
            const real wgt = kernel.value(std::sqrt(r2));
            sum -= p.velocity[j] * (wgt * d_w / front(j, x_wj));
            weight += wgt;
        });
        return std::pair{weight > 0 ? sum * (1 / weight) : Vec<D>{}, weight > 0};
    };
    auto fluid_neighbours = [&](std::size_t w, auto&& add) { grid.for_each_fluid_neighbour(p, w, add); };
    auto seeing_walls = [&](std::size_t w, auto&& add) {
        grid.for_each_neighbour(p, w, [&](std::size_t k, const Vec<D>& x_wk, real r2) {
            if (is_wall(p.kind[k]) && sees_fluid[k] && p.wall_depth[k] > 0) add(k, x_wk, r2);
        });
    };
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::size_t w = std::size_t(i);
        if (!is_wall(p.kind[w])) continue;
        if (p.wall_depth[w] <= 0) { p.velocity[w] = Vec<D>{}; sees_fluid[w] = 1; continue; }  // on the surface
        if (!grid.fluid_near(p, w)) { p.velocity[w] = Vec<D>{}; continue; }
        const Vec<D> nw = p.wall_normal[w];
        const auto [v, seen] = extrapolate(w, fluid_neighbours,
            [&](std::size_t, const Vec<D>& x_wj) { return std::max(min_distance, -dot(x_wj, nw) - p.wall_depth[w]); });
        p.velocity[w] = v;
        sees_fluid[w] = seen;
    }
    const std::vector<char> near_seeing = grid.cells_near(grid.cells_holding(sees_fluid));
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::size_t w = std::size_t(i);
        if (!is_wall(p.kind[w]) || sees_fluid[w]) continue;
        // Only walls that a fluid-seeing wall can reach matter (for that wall's strain rate).
        if (!near_seeing[grid.cell_of(p, w)]) { p.velocity[w] = Vec<D>{}; continue; }
        // Wall particles k in front of this one carry -(d_k/d_j) v_j; scaling by d_w / d_k
        // (the sign is already in v_k) continues the same straight profile.
        const auto [v, seen] = extrapolate(w, seeing_walls, [&](std::size_t k, const Vec<D>&) { return -p.wall_depth[k]; });
        p.velocity[w] = seen ? v : Vec<D>{};
    }
}

}  // namespace sphcast
