#pragma once
// The loop layer's plain loops over particles (or any index range), on OpenMP threads; the
// neighbour sums are in exec/loops.hpp. Every result is made by one thread, so results do not
// depend on the thread count.
#include <cstddef>
#include <limits>
#include <utility>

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

// The smallest first and second members of f(i) over [0, n) (+infinity for none).
template <class F>
std::pair<double, double> min_pair_over_particles(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
    double a = std::numeric_limits<double>::infinity(), b = a;
#pragma omp parallel for schedule(dynamic, 64) reduction(min : a, b)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        const auto [x, y] = f(std::size_t(i));
        if (x < a) a = x;
        if (y < b) b = y;
    }
    return {a, b};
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

}  // namespace sphcast
