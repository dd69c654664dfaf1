#pragma once
// Lanes for the neighbour loops. A pair term is written once for a number type R that is
// either one float (a scalar loop, or one GPU thread) or a pack of floats (the CPU loop layer
// runs a pack of neighbours at a time); the helpers below give both the same spelling.
// Masks say which lanes hold a real neighbour: sums add only where the mask is set, so lanes
// past a cell's end or beyond the support can hold anything, even NaN.
#include <cmath>
#include <type_traits>
// GCC 12's AVX-512 intrinsics, inlined into the simd types, trip -Wmaybe-uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#include <experimental/simd>
#pragma GCC diagnostic pop

#include "sphcast/core/vec.hpp"

namespace sphcast {

namespace stdx = std::experimental;

// The machine's own pack (16 floats with AVX-512, 8 with AVX2); any width gives the same physics.
using Pack = stdx::native_simd<float>;
using PackMask = Pack::mask_type;
inline constexpr int pack_width = int(Pack::size());

// The number types a pair term runs on: one float, or a pack of them. (Constraining to these
// keeps a call like kernel.value(0) from computing in int.)
template <class R>
concept Lane = std::is_same_v<R, float> || std::is_same_v<R, Pack>;

template <class R> struct MaskOf { using type = bool; };
template <> struct MaskOf<Pack> { using type = PackMask; };
template <class R> using Mask = typename MaskOf<R>::type;

inline float select(bool m, float a, float b) { return m ? a : b; }
inline Pack select(const PackMask& m, const Pack& a, const Pack& b) {
    Pack r = b;
    stdx::where(m, r) = a;
    return r;
}

// sum += value where the mask is set.
inline void add_where(bool m, float& sum, float value) { if (m) sum += value; }
inline void add_where(const PackMask& m, Pack& sum, const Pack& value) { stdx::where(m, sum) += value; }

template <int D, class R, class M>
void add_where(const M& m, Vec<D, R>& sum, const Vec<D, R>& value) {
    for (int a = 0; a < D; ++a) add_where(m, sum[a], value[a]);
}

// A float vector as the same vector in every lane.
template <class R, int D>
Vec<D, R> broadcast(const Vec<D>& v) {
    Vec<D, R> out;
    for (int a = 0; a < D; ++a) out[a] = R(v[a]);
    return out;
}

// running = max(running, value) where the mask is set.
inline void max_where(bool m, float& running, float value) { if (m && value > running) running = value; }
inline void max_where(const PackMask& m, Pack& running, const Pack& value) {
    stdx::where(m && value > running, running) = value;
}

// a * b + c rounded once.
inline float fma_of(float a, float b, float c) { return std::fma(a, b, c); }
inline Pack fma_of(const Pack& a, const Pack& b, const Pack& c) {
#if defined(__AVX512F__)
    return Pack(_mm512_fmadd_ps(static_cast<__m512>(a), static_cast<__m512>(b), static_cast<__m512>(c)));
#else
    return stdx::fma(a, b, c);
#endif
}

inline float sqrt_of(float x) { return std::sqrt(x); }
inline Pack sqrt_of(const Pack& x) { return stdx::sqrt(x); }
inline float max_of(float a, float b) { return a > b ? a : b; }
inline float min_of(float a, float b) { return a < b ? a : b; }
inline Pack min_of(const Pack& a, const Pack& b) { return stdx::min(a, b); }
inline Pack max_of(const Pack& a, const Pack& b) { return stdx::max(a, b); }

// For the few sums that must be carried in double (the MLS filter): f(l) for each lane l the
// mask sets, and lane l of a value.
template <class F> void for_each_lane(bool m, F&& f) { if (m) f(0); }
template <class F> void for_each_lane(const PackMask& m, F&& f) {
    for (int l = 0; l < pack_width; ++l)
        if (m[l]) f(l);
}
inline float lane(float x, int) { return x; }
inline float lane(const Pack& x, int l) { return x[l]; }

// A per-lane sum or maximum folded to one float, in a fixed order (results do not depend on
// the thread count).
inline float total(float x) { return x; }
inline float total(const Pack& x) { return stdx::reduce(x); }
inline float largest(float x) { return x; }
inline float largest(const Pack& x) { return stdx::hmax(x); }

inline bool any_of_mask(bool m) { return m; }
inline bool any_of_mask(const PackMask& m) { return stdx::any_of(m); }

// Loads lanes [j, j + width) of a column (padded, so reading past its end is safe).
template <class R> R load(const float* column, std::size_t j);
template <> inline float load<float>(const float* column, std::size_t j) { return column[j]; }
template <> inline Pack load<Pack>(const float* column, std::size_t j) {
    return Pack(column + j, stdx::element_aligned);
}

}  // namespace sphcast
