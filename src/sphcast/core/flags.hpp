#pragma once
// Run-time choices made once per run into compile-time ones: with_flags(f, a, b) calls
// f(std::bool_constant<a>{}, std::bool_constant<b>{}), so f can pick the terms of a pass with
// `if constexpr` and the inner loops never test the choice again (DualSPHysics does the same
// with its template parameters).
#include <type_traits>
#include <utility>

namespace sphcast {

template <class F>
decltype(auto) with_flags(F&& f) { return f(); }

template <class F, class... B>
decltype(auto) with_flags(F&& f, bool first, B... rest) {
    if (first) return with_flags([&](auto... r) { return f(std::true_type{}, r...); }, rest...);
    return with_flags([&](auto... r) { return f(std::false_type{}, r...); }, rest...);
}

// The same for a choice among N: with_choice<N>(f, k) calls f(std::integral_constant<int, k>{}).
template <int N, class F>
decltype(auto) with_choice(F&& f, int k) {
    if constexpr (N == 1) return f(std::integral_constant<int, 0>{});
    else {
        if (k == N - 1) return f(std::integral_constant<int, N - 1>{});
        return with_choice<N - 1>(f, k);
    }
}

// A term left out of a pass.
struct NoTerm {
    static constexpr unsigned reads = 0;
    template <class... A> void pair(A&&...) const {}
};

// The term where the flag is on, else NoTerm.
template <bool On, class T>
auto term_if(const T& t) {
    if constexpr (On) return t;
    else return NoTerm{};
}

}  // namespace sphcast
