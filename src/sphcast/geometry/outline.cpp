#include "sphcast/geometry/outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sphcast {
namespace {

Vec2d unit(const Vec2d& v) {
    const double n = norm(v);
    return n > 0 ? v * (1 / n) : Vec2d{};
}

// Into-cavity normal of the wall surface at vertex i: the mean of the adjacent edges' left
// normals (an open path's end vertex has only one edge).
Vec2d vertex_normal(const std::vector<Vec2d>& path, bool closed, std::size_t i) {
    const std::size_t n = path.size();
    Vec2d sum{};
    if (i + 1 < n || closed) sum += unit(left_normal(path[(i + 1) % n] - path[i]));
    if (i > 0 || closed) sum += unit(left_normal(path[i] - path[(i + n - 1) % n]));
    return unit(sum);
}

}  // namespace

Vec2d closest_on_segment(const Vec2d& x, const Vec2d& a, const Vec2d& b) {
    const Vec2d d = b - a;
    const double len2 = norm2(d);
    if (len2 == 0) return a;
    const double t = std::clamp(dot(x - a, d) / len2, 0.0, 1.0);
    return a + d * t;
}

double signed_area(const std::vector<Vec2d>& loop) {
    double s = 0;
    for (std::size_t i = 0, n = loop.size(); i < n; ++i) s += cross(loop[i], loop[(i + 1) % n]);
    return 0.5 * s;
}

bool inside_loop(const std::vector<Vec2d>& loop, const Vec2d& x) {
    bool in = false;
    for (std::size_t i = 0, n = loop.size(); i < n; ++i) {
        const Vec2d& p = loop[i];
        const Vec2d& q = loop[(i + 1) % n];
        if ((p[1] > x[1]) == (q[1] > x[1])) continue;
        const double xc = p[0] + (x[1] - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
        if (x[0] < xc) in = !in;
    }
    return in;
}

WallPoint nearest_on_path(const std::vector<Vec2d>& path, bool closed, const Vec2d& x) {
    const std::size_t n = path.size();
    const std::size_t edges = closed ? n : n - 1;
    WallPoint best;
    best.distance = std::numeric_limits<double>::infinity();
    Vec2d surface{};
    for (std::size_t i = 0; i < edges; ++i) {
        const Vec2d& a = path[i];
        const Vec2d& b = path[(i + 1) % n];
        const Vec2d p = closest_on_segment(x, a, b);
        const double d = norm(x - p);
        if (d >= best.distance) continue;
        best.point = p;
        best.distance = d;
        // At an end of the edge the surface normal is the vertex's, so corners get one normal.
        if (p == a) surface = vertex_normal(path, closed, i);
        else if (p == b) surface = vertex_normal(path, closed, (i + 1) % n);
        else surface = unit(left_normal(b - a));
    }
    // Off the surface the normal is along the line to the closest point, which is the exact
    // direction to the wall also round corners; on it, the surface normal.
    const double tiny = 1e-12 * std::max(1.0, norm(x));
    if (best.distance > tiny) {
        const Vec2d along = (best.point - x) * (1 / best.distance);
        best.normal = dot(along, surface) >= 0 ? along : -along;
    } else {
        best.normal = surface;
    }
    return best;
}

double Outline2D::area() const {
    double s = 0;
    for (const auto& c : contours) s += signed_area(c);
    return s;
}

double Outline2D::perimeter() const {
    double s = 0;
    for (const auto& c : contours)
        for (std::size_t i = 0, n = c.size(); i < n; ++i) s += norm(c[(i + 1) % n] - c[i]);
    return s;
}

bool Outline2D::inside(const Vec2d& x) const {
    bool in = false;
    for (const auto& c : contours) in ^= inside_loop(c, x);
    return in;
}

WallPoint Outline2D::nearest_wall(const Vec2d& x) const {
    WallPoint best;
    best.distance = std::numeric_limits<double>::infinity();
    for (std::size_t w = 0; w < walls.size(); ++w) {
        if (walls[w].size() < 2) continue;
        WallPoint p = nearest_on_path(walls[w], wall_closed[w], x);
        if (p.distance < best.distance) {
            best = p;
            best.wall = w;
        }
    }
    return best;
}

Bounds2D Outline2D::bounds() const {
    const double inf = std::numeric_limits<double>::infinity();
    Bounds2D b{Vec2d{{inf, inf}}, Vec2d{{-inf, -inf}}};
    for (const auto& c : contours)
        for (const Vec2d& p : c)
            for (int k = 0; k < 2; ++k) {
                b.lo[k] = std::min(b.lo[k], p[k]);
                b.hi[k] = std::max(b.hi[k], p[k]);
            }
    return b;
}

}  // namespace sphcast
