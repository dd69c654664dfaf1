#pragma once
// The loop layer: the one place that knows how the loops over particles run. The physics
// says what happens for one particle (or one particle pair); these functions run it over a
// group, here on OpenMP threads with SIMD packs of neighbours. An MPI halo exchange or a GPU
// kernel launch replaces these functions and the storage, not the terms.
//
// Every particle's result is computed by one thread in a fixed order, so results do not
// depend on the thread count.
#include <cstddef>
#include <limits>

#include "sphcast/core/simd.hpp"
#include "sphcast/neighbours/pair.hpp"

namespace sphcast {

// f(i) for i in [0, n): cheap, even work per particle.
template <class F>
void for_each_particle(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) f(std::size_t(i));
}

// f(i) for i in [0, n) where the work per particle varies (neighbour sums).
template <class F>
void for_each_particle_balanced(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < count; ++i) f(std::size_t(i));
}

// The smallest f(i) over [0, n) (+infinity for none); f does a neighbour sum.
template <class F>
double min_over_particles(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
    double low = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(dynamic, 64) reduction(min : low)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        const double v = f(std::size_t(i));
        if (v < low) low = v;
    }
    return low;
}

// The largest f(i) over [0, n) (0 for none).
template <class F>
double max_over_particles(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
    double high = 0;
#pragma omp parallel for schedule(static) reduction(max : high)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        const double v = f(std::size_t(i));
        if (v > high) high = v;
    }
    return high;
}

// One source group as a neighbour sum sees it: its neighbour search, its positions and the
// fields its terms read. `self` marks the target's own group, whose particle i is left out.
template <int D, class Search, class View>
struct Source {
    const Search& search;
    const VectorRef<D>& position;
    const View& fields;
    bool self = false;
};

template <class Term>
concept NeedsKernelValue = requires { Term::needs_w; } && Term::needs_w;

// The neighbour sum of particle i (at x_i) over one source group: every term's pair function
// for each pack of neighbours within the kernel's support, adding into the sums s.
// Flattened: every call inside (the terms, the kernel, the pack arithmetic) is inlined.
template <int D, class Kernel, class Sums, class Search, class View, class... Terms>
[[gnu::flatten]] void gather(Sums& s, std::size_t i, const Vec<D>& x_i, const Kernel& kernel, const Source<D, Search, View>& source,
            const Terms&... terms) {
    constexpr bool needs_w = (NeedsKernelValue<Terms> || ...);
    const real support2 = kernel.support() * kernel.support();
    static const Pack lane([](int l) { return float(l); });
    source.search.for_each_range(x_i, [&](std::uint32_t begin, std::uint32_t end, const Vec<D>& shift) {
        const Vec<D, Pack> x_shifted = broadcast<Pack>(x_i + shift);
        for (std::uint32_t j = begin; j < end; j += pack_width) {
            Pair<D, Pack> p;
            p.i = i;
            p.j = j;
            p.x_ij = x_shifted - source.position.template load<Pack>(j);
            p.r2 = norm2(p.x_ij);
            p.near = lane < float(std::min<std::uint32_t>(end - j, pack_width)) && p.r2 < support2;
            if (source.self && i >= j && i < j + pack_width) p.near = p.near && lane != float(i - j);
            if (!stdx::any_of(p.near)) continue;
            p.r = stdx::sqrt(p.r2);
            p.dw = kernel.dwdr_over_r(p.r);
            if constexpr (needs_w) p.w = kernel.value(p.r);
            (terms.pair(s, p, source.fields), ...);
        }
    });
}

}  // namespace sphcast
