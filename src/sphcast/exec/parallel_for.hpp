#pragma once
// The loop layer's plain loops over particles (or any index range), on OpenMP threads; the
// neighbour sums are in exec/loops.hpp. Every result is made by one thread, so results do not
// depend on the thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>

namespace sphcast {

// The particles a loop computes: [0, size) less the ghost copies of other processes'
// particles in a distributed run (halo[i] != 0), whose values their owners compute and send.
// While some ghosts' values are still on their way (`arrive` set), the loop computes the
// particles that read no ghost first (edge[i] == 0), then waits for them (arrive()) and
// computes those within a support of another process's part: communication overlaps compute.
struct Targets {
    Targets(std::size_t n, const std::uint8_t* ghost) : size(n), halo(ghost) {}
    std::size_t size = 0;
    const std::uint8_t* halo = nullptr;
    const std::uint8_t* edge = nullptr;
    std::function<void()> arrive;
    bool skips(std::size_t i) const { return halo && halo[i]; }
};

namespace detail {
// loop(takes) once over the targets, or with values in flight twice: the interior, the arrival,
// then the edge. takes(i) says whether the round computes particle i.
template <class Loop>
void in_rounds(const Targets& t, Loop&& loop) {
    if (!t.arrive) {
        loop([&](std::size_t i) { return !t.skips(i); });
        return;
    }
    loop([&](std::size_t i) { return !t.skips(i) && !t.edge[i]; });
    t.arrive();
    loop([&](std::size_t i) { return !t.skips(i) && t.edge[i]; });
}
}  // namespace detail

// f(i) for i in [0, n): cheap, even work per particle.
template <class F>
void for_each_particle(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) f(std::size_t(i));
}
template <class F>
void for_each_particle(const Targets& t, F&& f) {
    detail::in_rounds(t, [&](auto takes) { for_each_particle(t.size, [&](std::size_t i) { if (takes(i)) f(i); }); });
}

// f(i) for i in [0, n) where the work per particle varies (neighbour sums).
template <class F>
void for_each_particle_balanced(std::size_t n, F&& f) {
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < count; ++i) f(std::size_t(i));
}
template <class F>
void for_each_particle_balanced(const Targets& t, F&& f) {
    detail::in_rounds(t, [&](auto takes) { for_each_particle_balanced(t.size, [&](std::size_t i) { if (takes(i)) f(i); }); });
}

// The smallest first and second members of f(i) over the targets (+infinity for none); f does
// a neighbour sum.
template <class F>
std::pair<double, double> min_pair_over_particles(const Targets& t, F&& f) {
    double a = std::numeric_limits<double>::infinity(), b = a;
    detail::in_rounds(t, [&](auto takes) {
        const std::ptrdiff_t count = std::ptrdiff_t(t.size);
#pragma omp parallel for schedule(dynamic, 64) reduction(min : a, b)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            if (!takes(std::size_t(i))) continue;
            const auto [x, y] = f(std::size_t(i));
            if (x < a) a = x;
            if (y < b) b = y;
        }
    });
    return {a, b};
}

// The smallest f(i) over the targets (+infinity for none); f does a neighbour sum.
template <class F>
double min_over_particles(const Targets& t, F&& f) {
    return min_pair_over_particles(t, [&](std::size_t i) { return std::pair{f(i), 0.0}; }).first;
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
