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

#include "sphcast/core/particle_group.hpp"
#include "sphcast/exec/parallel_for.hpp"
#include "sphcast/core/simd.hpp"
#include "sphcast/neighbours/pair.hpp"

namespace sphcast {

// One source group as a neighbour sum sees it: its neighbour search, its positions and the
// fields its terms read (a view such as physics/flow_fields.hpp's FlowView, which names its
// float columns for staging). `self` marks the target's own group, whose particle i is left out.
template <int D, class Search, class View>
struct Source {
    const Search& search;
    const VectorRef<D>& position;
    const View& fields;
    bool self = false;
};

template <class Term>
concept NeedsKernelValue = requires { Term::needs_w; } && Term::needs_w;

// The neighbours of one particle in one source group, packed: the pair vectors and a copy of
// each source field the terms read. Candidates are tested a pack at a time and the neighbours
// among them compressed into these buffers, so the terms then run on full packs of real
// neighbours with contiguous loads (about 1 candidate in 5 is a neighbour when cells are one
// support wide). The distances are not staged: the terms recompute them from the pair vectors
// in the filter's order of operations, which gives the filter's values bit for bit and saves
// copying a column of every candidate pack that holds a neighbour.
template <int D, int Columns>
struct Staging {
    static constexpr int capacity = 256;  // staged neighbours before the terms run on them
    static constexpr int stride = capacity + 2 * pack_width;
    alignas(64) float x[D][stride];
    alignas(64) float column[Columns > 0 ? Columns : 1][stride];
};

namespace detail {

// |x|^2 as the candidate filter computes it (gather), one fused multiply-add per axis.
template <int D, class R>
inline R squared_norm_as_filtered(const Vec<D, R>& x) {
    R r2 = x[0] * x[0];
    for (int a = 1; a < D; ++a) r2 = fma_of(x[a], x[a], r2);
    return r2;
}

// This thread's staging buffers for `Columns` columns, shared by every gather that stages as
// many: thread-local storage lives on each thread's stack, and one buffer per gather (there
// are hundreds) took 3 MB of every OpenMP thread's stack.
template <int D, int Columns>
Staging<D, Columns>& staging() {
    thread_local Staging<D, Columns> st;
    return st;
}

// Runs the terms on staged neighbours [0, count) (count a multiple of the pack width unless
// it is the last call for this particle).
template <int D, class Kernel, class Sums, class View, class Stage, class... Terms>
inline void run_staged(Sums& s, std::size_t i, const Kernel& kernel, const View& staged, const Stage& st, int count,
                       const Terms&... terms) {
    constexpr bool needs_w = (NeedsKernelValue<Terms> || ...);
    static const Pack lane([](int l) { return float(l); });
    for (int k = 0; k < count; k += pack_width) {
        Pair<D, Pack> p;
        p.i = i;
        p.j = std::size_t(k);
        p.near = lane < float(std::min(count - k, pack_width));
        for (int a = 0; a < D; ++a) p.x_ij[a] = Pack(st.x[a] + k, stdx::element_aligned);
        p.r2 = squared_norm_as_filtered<D>(p.x_ij);
        p.r = stdx::sqrt(p.r2);
        p.dw = kernel.dwdr_over_r(p.r);
        if constexpr (needs_w) p.w = kernel.value(p.r);
        (terms.pair(s, p, staged), ...);
    }
}

}  // namespace detail

// The neighbour sum of particle i (at x_i) over one source group: every term's pair function
// for each pack of neighbours within the kernel's support, adding into the sums s. The
// neighbours are visited in a fixed order (the search's ranges, then index order).
// Flattened: every call inside (the terms, the kernel, the pack arithmetic) is inlined. The
// sanitizer build leaves it out (SPHCAST_NO_FLATTEN): instrumenting the flattened gathers
// took a quarter of an hour per scheme unit.
#ifdef SPHCAST_NO_FLATTEN
#define SPHCAST_FLATTEN
#else
#define SPHCAST_FLATTEN [[gnu::flatten]]
#endif
template <int D, class Kernel, class Sums, class Search, class View, class... Terms>
SPHCAST_FLATTEN void gather(Sums& s, std::size_t i, const Vec<D>& x_i, const Kernel& kernel,
                             const Source<D, Search, View>& source, const Terms&... terms) {
    constexpr unsigned reads = (Terms::reads | ... | 0u);
    constexpr int columns = View::columns(reads);
    using Stage = Staging<D, columns>;
    Stage& st = detail::staging<D, columns>();
    // A view of the source's fields pointing at this thread's staged copies (set up once),
    // and the source columns to copy.
    thread_local const View staged = [&] {
        View v{};
        int c = 0;
        v.for_each_column(reads, [&](auto& col) { col = st.column[c++]; });
        return v;
    }();
    const float* src[columns > 0 ? columns : 1] = {};
    {
        int c = 0;
        source.fields.for_each_column(reads, [&](float* col) { src[c++] = col; });
    }
    const real support2 = kernel.support() * kernel.support();
    // Locals, so that the staging stores cannot be taken to alias them.
    const bool self = source.self;
    const float* pos[D];
    for (int a = 0; a < D; ++a) pos[a] = source.position.c[a];
    int n = 0;
    auto flush_full = [&] {
        const int full = n / pack_width * pack_width;
        detail::run_staged<D>(s, i, kernel, staged, st, full, terms...);
        const int left = n - full;
        for (int k = 0; k < left; ++k) {
            for (int a = 0; a < D; ++a) st.x[a][k] = st.x[a][full + k];
            for (int c = 0; c < columns; ++c) st.column[c][k] = st.column[c][full + k];
        }
        n = left;
    };
    source.search.for_each_range(x_i, [&](std::uint32_t begin, std::uint32_t end, const Vec<D>& shift) {
        const Vec<D> xs = x_i + shift;
#if defined(__AVX512F__)
        __m512 xi[D];
        for (int a = 0; a < D; ++a) xi[a] = _mm512_set1_ps(xs[a]);
        const __m512 reach = _mm512_set1_ps(support2);
        for (std::uint32_t j = begin; j < end; j += 16) {
            const std::uint32_t left = end - j;
            __mmask16 m = left >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << left) - 1);
            __m512 dx[D];
            __m512 r2 = _mm512_setzero_ps();
            for (int a = 0; a < D; ++a) {
                dx[a] = _mm512_sub_ps(xi[a], _mm512_loadu_ps(pos[a] + j));
                r2 = _mm512_fmadd_ps(dx[a], dx[a], r2);
            }
            m = _mm512_mask_cmp_ps_mask(m, r2, reach, _CMP_LT_OQ);
            if (self && i >= j && i < j + 16) m &= __mmask16(~(1u << (i - j)));
            if (!m) continue;
            for (int a = 0; a < D; ++a) _mm512_storeu_ps(st.x[a] + n, _mm512_maskz_compress_ps(m, dx[a]));
            for (int c = 0; c < columns; ++c)
                _mm512_storeu_ps(st.column[c] + n, _mm512_maskz_compress_ps(m, _mm512_loadu_ps(src[c] + j)));
            n += __builtin_popcount(m);
            if (n >= Stage::capacity) flush_full();
        }
#else
        for (std::uint32_t j = begin; j < end; ++j) {
            if (self && j == i) continue;
            Vec<D> dx;
            for (int a = 0; a < D; ++a) dx[a] = xs[a] - pos[a][j];
            if (!(detail::squared_norm_as_filtered<D>(dx) < support2)) continue;
            for (int a = 0; a < D; ++a) st.x[a][n] = dx[a];
            for (int c = 0; c < columns; ++c) st.column[c][n] = src[c][j];
            if (++n >= Stage::capacity) flush_full();
        }
#endif
    });
    detail::run_staged<D>(s, i, kernel, staged, st, n, terms...);
}

}  // namespace sphcast
