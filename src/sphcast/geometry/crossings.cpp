#include "sphcast/geometry/crossings.hpp"

#include <algorithm>
#include <cmath>

namespace sphcast {
namespace {

struct Edge {
    Vec2d a, b;
    std::size_t loop, index, count;  // count: edges in its loop
    double xmin, xmax;
};

bool neighbours(const Edge& e, const Edge& f) {
    if (e.loop != f.loop) return false;
    const std::size_t d = e.index > f.index ? e.index - f.index : f.index - e.index;
    return d == 1 || d + 1 == e.count;
}

// Where segments ab and cd meet within tol, if they do (for overlapping parallel segments:
// the start of the overlap).
std::optional<Vec2d> segment_hit(const Vec2d& a, const Vec2d& b, const Vec2d& c, const Vec2d& d, double tol) {
    const Vec2d r = b - a, s = d - c;
    const double lr = norm(r), ls = norm(s);
    const double den = cross(r, s);
    if (std::abs(den) > 1e-12 * lr * ls) {
        const double t = cross(c - a, s) / den;
        const double u = cross(c - a, r) / den;
        const double et = tol / lr, eu = tol / ls;
        if (t < -et || t > 1 + et || u < -eu || u > 1 + eu) return std::nullopt;
        return a + r * std::clamp(t, 0.0, 1.0);
    }
    if (std::abs(cross(r, c - a)) / lr > tol) return std::nullopt;  // parallel, apart
    const double tc = dot(c - a, r) / (lr * lr), td = dot(d - a, r) / (lr * lr);
    const double lo = std::max(0.0, std::min(tc, td)), hi = std::min(1.0, std::max(tc, td));
    if (hi < lo - tol / lr) return std::nullopt;
    return a + r * lo;
}

// A loop doubling back at vertex b (edges ab and bc antiparallel) is an overlap that the
// neighbour-skipping test below cannot see.
std::optional<Vec2d> spike(const Edge& e, const Edge& f) {
    const Vec2d u = e.b - e.a, v = f.b - f.a;
    if (std::abs(cross(u, v)) <= 1e-9 * norm(u) * norm(v) && dot(u, v) < 0) return e.b;
    return std::nullopt;
}

std::vector<Edge> edges_of(const std::vector<std::vector<Vec2d>>& loops) {
    std::vector<Edge> edges;
    for (std::size_t l = 0; l < loops.size(); ++l) {
        const auto& p = loops[l];
        for (std::size_t i = 0, n = p.size(); i < n; ++i) {
            const Vec2d& a = p[i];
            const Vec2d& b = p[(i + 1) % n];
            edges.push_back({a, b, l, i, n, std::min(a[0], b[0]), std::max(a[0], b[0])});
        }
    }
    return edges;
}

}  // namespace

std::optional<Crossing> find_crossing(const std::vector<std::vector<Vec2d>>& loops, double tol) {
    std::vector<Edge> edges = edges_of(loops);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const Edge& e = edges[i];
        const Edge& f = edges[e.index + 1 == e.count ? i + 1 - e.count : i + 1];
        if (auto at = spike(e, f)) return Crossing{*at, e.loop, e.loop};
    }
    // Sweep in x: only edges whose x ranges overlap can meet.
    std::sort(edges.begin(), edges.end(), [](const Edge& e, const Edge& f) {
        return e.xmin < f.xmin || (e.xmin == f.xmin && (e.loop < f.loop || (e.loop == f.loop && e.index < f.index)));
    });
    std::optional<Crossing> first;
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const Edge& e = edges[i];
        for (std::size_t j = i + 1; j < edges.size() && edges[j].xmin <= e.xmax + tol; ++j) {
            const Edge& f = edges[j];
            if (neighbours(e, f)) continue;
            if (std::min(f.a[1], f.b[1]) > std::max(e.a[1], e.b[1]) + tol ||
                std::min(e.a[1], e.b[1]) > std::max(f.a[1], f.b[1]) + tol)
                continue;
            if (auto at = segment_hit(e.a, e.b, f.a, f.b, tol)) {
                // The leftmost crossing, so the report does not depend on the sort's tie order.
                if (!first || (*at)[0] < first->at[0]) first = Crossing{*at, std::min(e.loop, f.loop), std::max(e.loop, f.loop)};
                break;
            }
        }
    }
    return first;
}

}  // namespace sphcast
