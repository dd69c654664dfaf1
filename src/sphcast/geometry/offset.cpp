#include "sphcast/geometry/offset.hpp"

#include <cmath>

namespace sphcast {
namespace {

Vec2d unit(const Vec2d& v) { return v * (1 / norm(v)); }
Vec2d right_normal(const Vec2d& d) { return -left_normal(d); }

Vec2d rotated(const Vec2d& v, double a) {
    const double c = std::cos(a), s = std::sin(a);
    return Vec2d{{c * v[0] - s * v[1], s * v[0] + c * v[1]}};
}

// Offset points at vertex p where the edge normal turns from o0 to o1 (unit, outward).
void corner(std::vector<Vec2d>& out, const Vec2d& p, const Vec2d& o0, const Vec2d& o1, double h, double arc_step) {
    const double turn = std::atan2(cross(o0, o1), dot(o0, o1));
    if (turn > 1e-12) {  // the offsets part: bridge them with an arc round p
        const int n = std::max(1, int(std::ceil(turn * h / arc_step)));
        for (int i = 0; i <= n; ++i) out.push_back(p + rotated(o0, turn * i / n) * h);
    } else if (turn > -2.8) {  // the offsets overlap: meet at the mitre point
        out.push_back(p + (o0 + o1) * (h / (1 + dot(o0, o1))));
    } else {  // nearly reversing: a mitre would reach far out, so keep both offset ends
        out.push_back(p + o0 * h);
        out.push_back(p + o1 * h);
    }
}

}  // namespace

Polyline2 raw_offset(const Polyline2& path, double h, double arc_step) {
    if (h == 0) return path;
    const auto& p = path.points;
    const std::size_t n = p.size();
    const std::size_t edges = path.closed ? n : n - 1;
    std::vector<Vec2d> o(edges);
    for (std::size_t i = 0; i < edges; ++i) o[i] = right_normal(unit(p[(i + 1) % n] - p[i]));
    Polyline2 out{{}, path.closed};
    if (!path.closed) out.points.push_back(p[0] + o[0] * h);
    for (std::size_t i = path.closed ? 0 : 1; i < (path.closed ? n : n - 1); ++i)
        corner(out.points, p[i], o[(i + edges - 1) % edges], o[i], h, arc_step);
    if (!path.closed) out.points.push_back(p[n - 1] + o[edges - 1] * h);
    return out;
}

namespace {

// Probes along the line: every vertex plus points splitting each edge into pieces <= step.
std::vector<Vec2d> probes(const Polyline2& line, double step) {
    const auto& p = line.points;
    const std::size_t n = p.size();
    std::vector<Vec2d> out;
    for (std::size_t i = 0; i < n; ++i) {
        out.push_back(p[i]);
        if (i + 1 == n && !line.closed) break;
        const Vec2d& q = p[(i + 1) % n];
        const int m = int(std::ceil(norm(q - p[i]) / step));
        for (int j = 1; j < m; ++j) out.push_back(p[i] + (q - p[i]) * (double(j) / m));
    }
    return out;
}

// The point between kept probe a and dropped probe b where keep stops holding.
Vec2d boundary(const Vec2d& a, const Vec2d& b, const std::function<bool(const Vec2d&)>& keep) {
    Vec2d in = a, out = b;
    for (int i = 0; i < 40; ++i) {
        const Vec2d mid = (in + out) * 0.5;
        (keep(mid) ? in : out) = mid;
    }
    return in;
}

}  // namespace

std::vector<Polyline2> kept_parts(const Polyline2& line, double step, const std::function<bool(const Vec2d&)>& keep) {
    std::vector<Vec2d> x = probes(line, step);
    std::vector<bool> k(x.size());
    std::size_t dropped = x.size();
    for (std::size_t i = 0; i < x.size(); ++i) {
        k[i] = keep(x[i]);
        if (!k[i] && dropped == x.size()) dropped = i;
    }
    if (dropped == x.size()) return {Polyline2{x, line.closed}};
    // Walk from a dropped probe (for loops, round to it again) collecting the kept runs.
    const std::size_t n = x.size();
    const std::size_t start = line.closed ? dropped : 0;
    const std::size_t count = line.closed ? n + 1 : n;
    std::vector<Polyline2> parts;
    Polyline2 run;
    for (std::size_t s = 0; s < count; ++s) {
        const std::size_t i = (start + s) % n;
        const std::size_t prev = (i + n - 1) % n;
        const bool has_prev = line.closed ? s > 0 : i > 0;
        if (k[i]) {
            if (run.points.empty() && has_prev && !k[prev]) run.points.push_back(boundary(x[i], x[prev], keep));
            run.points.push_back(x[i]);
        } else if (!run.points.empty()) {
            run.points.push_back(boundary(x[prev], x[i], keep));
            parts.push_back(std::move(run));
            run = {};
        }
    }
    if (!run.points.empty()) parts.push_back(std::move(run));
    return parts;
}

}  // namespace sphcast
