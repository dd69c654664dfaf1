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
// particles that read no ghost first (edge[i] == 0), in slices with a call to progress()
// after each (messages move only while their processes are in MPI), then waits for them
// (arrive()) and computes those within a support of another process's part.
struct Targets {
    Targets(std::size_t n, const std::uint8_t* ghost) : size(n), halo(ghost) {}
    std::size_t size = 0;
    const std::uint8_t* halo = nullptr;
    const std::uint8_t* edge = nullptr;
    std::function<void()> progress, arrive;
    bool skips(std::size_t i) const { return halo && halo[i]; }
};

namespace detail {
// loop(begin, end, takes) over the targets: once, or with values in flight over the interior
// in slices, then the arrival, then the edge. takes(i) says whether particle i is in the round.
template <class Loop>
void in_rounds(const Targets& t, Loop&& loop) {
    if (!t.arrive) {
        loop(0, t.size, [&](std::size_t i) { return !t.skips(i); });
        return;
    }
    constexpr std::size_t slices = 8;
    for (std::size_t k = 0; k < slices; ++k) {
        loop(t.size * k / slices, t.size * (k + 1) / slices, [&](std::size_t i) { return !t.skips(i) && !t.edge[i]; });
        t.progress();
    }
    t.arrive();
    loop(0, t.size, [&](std::size_t i) { return !t.skips(i) && t.edge[i]; });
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
    detail::in_rounds(t, [&](std::size_t begin, std::size_t end, auto takes) {
        for_each_particle(end - begin, [&](std::size_t k) { if (takes(begin + k)) f(begin + k); });
    });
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
    detail::in_rounds(t, [&](std::size_t begin, std::size_t end, auto takes) {
        for_each_particle_balanced(end - begin, [&](std::size_t k) { if (takes(begin + k)) f(begin + k); });
    });
}

// The smallest first and second members of f(i) over the targets (+infinity for none); f does
// a neighbour sum.
template <class F>
std::pair<double, double> min_pair_over_particles(const Targets& t, F&& f) {
    double a = std::numeric_limits<double>::infinity(), b = a;
    detail::in_rounds(t, [&](std::size_t begin, std::size_t end, auto takes) {
        const std::ptrdiff_t first = std::ptrdiff_t(begin), last = std::ptrdiff_t(end);
#pragma omp parallel for schedule(dynamic, 64) reduction(min : a, b)
        for (std::ptrdiff_t i = first; i < last; ++i) {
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
