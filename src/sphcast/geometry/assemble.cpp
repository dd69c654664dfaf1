#include "sphcast/geometry/assemble.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/crossings.hpp"
#include "sphcast/geometry/point_text.hpp"

namespace sphcast {
namespace {

using Path = std::vector<Vec2d>;

// Closest point to x on any open path or loop.
Vec2d nearest_outline_point(const Chains& c, const Vec2d& x) {
    Vec2d best = x;
    double d = std::numeric_limits<double>::infinity();
    auto consider = [&](const Path& p, bool closed) {
        const WallPoint w = nearest_on_path(p, closed, x);
        if (w.distance < d) { d = w.distance; best = w.point; }
    };
    for (const Path& p : c.open) consider(p, false);
    for (const Path& p : c.loops) consider(p, true);
    return best;
}

void check_inlet_end(const Chains& c, const Vec2d& end, double tol) {
    const Vec2d near = nearest_outline_point(c, end);
    const double d = norm(near - end);
    if (d <= tol) return;
    throw InputError("the inlet end " + point_text(end) + " is not on the outline: the nearest wall point is " +
                     point_text(near) + ", " + coordinate_text(d) +
                     " away; move the inlet's ends onto the wall ends (or wall vertices) at the gate");
}

// Index of the vertex at p, inserting one on the edge p lies on; none if p is off the loop.
std::optional<std::size_t> vertex_at(Path& loop, const Vec2d& p, double tol) {
    for (std::size_t i = 0; i < loop.size(); ++i)
        if (norm(loop[i] - p) <= tol) return i;
    for (std::size_t i = 0, n = loop.size(); i < n; ++i)
        if (norm(closest_on_segment(p, loop[i], loop[(i + 1) % n]) - p) <= tol) {
            loop.insert(loop.begin() + std::ptrdiff_t(i + 1), p);
            return i + 1;
        }
    return std::nullopt;
}

// Loop vertices from i forward to j, both included.
Path stretch(const Path& loop, std::size_t i, std::size_t j) {
    Path out;
    for (std::size_t k = i;; k = (k + 1) % loop.size()) {
        out.push_back(loop[k]);
        if (k == j) return out;
    }
}

bool straight(const Path& p, const InletSegment& s, double tol) {
    for (const Vec2d& x : p)
        if (norm(closest_on_segment(x, s.a, s.b) - x) > tol) return false;
    return true;
}

// The wall path of a closed loop that holds both inlet ends: the loop less the straight
// stretch between them, from one end round to the other.
std::optional<Path> open_at_inlet(Path loop, const InletSegment& s, double tol) {
    if (!vertex_at(loop, s.a, tol) || !vertex_at(loop, s.b, tol)) return std::nullopt;
    // Both are vertices now; look a up again, as inserting b may have moved it.
    const std::size_t ia = *vertex_at(loop, s.a, tol), ib = *vertex_at(loop, s.b, tol);
    if (ia == ib) return std::nullopt;
    if (straight(stretch(loop, ia, ib), s, tol)) return stretch(loop, ib, ia);
    if (straight(stretch(loop, ib, ia), s, tol)) return stretch(loop, ia, ib);
    throw InputError("the inlet from " + point_text(s.a) + " to " + point_text(s.b) +
                     " has both ends on a closed contour, but the contour between them is not that straight "
                     "segment; draw the inlet where the walls run straight across the gate");
}

// Ends of open paths, less those at the inlet's ends (the inlet joins those).
std::string dangling_ends(const Chains& c, const std::optional<InletSegment>& inlet, double tol) {
    std::string ends;
    for (const Path& p : c.open)
        for (const Vec2d& e : {p.front(), p.back()}) {
            if (inlet && (norm(e - inlet->a) <= tol || norm(e - inlet->b) <= tol)) continue;
            ends += (ends.empty() ? "" : ", ") + point_text(e);
        }
    return ends;
}

[[noreturn]] void throw_open(const std::string& ends) {
    throw InputError("the walls do not form closed contours: an open contour has dangling ends at " + ends +
                     "; join the entities there (ends must coincide) or put the inlet across the gap");
}

// Removes and returns the wall path that the inlet closes or opens.
Path take_inlet_path(Chains& c, const InletSegment& s, double tol) {
    check_inlet_end(c, s.a, tol);
    check_inlet_end(c, s.b, tol);
    auto near = [&](const Vec2d& p, const Vec2d& q) { return norm(p - q) <= tol; };
    for (std::size_t k = 0; k < c.open.size(); ++k) {
        const Path& p = c.open[k];
        if ((near(p.front(), s.a) && near(p.back(), s.b)) || (near(p.front(), s.b) && near(p.back(), s.a))) {
            Path out = p;
            c.open.erase(c.open.begin() + std::ptrdiff_t(k));
            return out;
        }
    }
    for (std::size_t k = 0; k < c.loops.size(); ++k)
        if (auto p = open_at_inlet(c.loops[k], s, tol)) {
            c.loops.erase(c.loops.begin() + std::ptrdiff_t(k));
            return *p;
        }
    if (const std::string ends = dangling_ends(c, s, tol); !ends.empty()) throw_open(ends);
    throw InputError("the inlet ends " + point_text(s.a) + " and " + point_text(s.b) +
                     " are not the two ends of one open wall path, nor both on one closed contour; the inlet must "
                     "close the gap that the walls leave at the gate");
}

void check_no_crossings(const std::vector<Path>& loops, double tol) {
    const auto x = find_crossing(loops, tol);
    if (!x) return;
    throw InputError(std::string(x->loop_a == x->loop_b ? "a contour crosses or touches itself" : "two contours cross or touch") +
                     " at " + point_text(x->at) + "; the cavity boundary must be simple loops that do not meet: "
                     "remove the overlap there");
}

// Outer loops counter-clockwise, holes (inside an odd number of others) clockwise.
bool needs_reversal(const std::vector<Path>& loops, std::size_t i) {
    int depth = 0;
    for (std::size_t j = 0; j < loops.size(); ++j)
        if (j != i && inside_loop(loops[j], loops[i].front())) ++depth;
    const bool ccw = signed_area(loops[i]) > 0;
    return ccw == (depth % 2 == 1);
}

Inlet2D inlet_of(const Path& contour) {
    Inlet2D in;
    in.b = contour.front();
    in.a = contour.back();
    in.centre = (in.a + in.b) * 0.5;
    in.width = norm(in.b - in.a);
    in.normal = left_normal(in.b - in.a) * (1 / in.width);
    return in;
}

}  // namespace

Outline2D assemble_outline(Chains chains, const std::optional<InletSegment>& inlet, double tol) {
    std::vector<Path> loops;
    if (inlet) loops.push_back(take_inlet_path(chains, *inlet, tol));
    if (!chains.open.empty()) throw_open(dangling_ends(chains, std::nullopt, tol));
    loops.insert(loops.end(), chains.loops.begin(), chains.loops.end());
    check_no_crossings(loops, tol * 1e-3);
    Outline2D out;
    for (std::size_t i = 0; i < loops.size(); ++i) {
        Path p = loops[i];
        if (needs_reversal(loops, i)) p = Path(p.rbegin(), p.rend());
        const bool inlet_path = inlet && i == 0;
        out.contours.push_back(p);
        out.walls.push_back(p);
        out.wall_closed.push_back(!inlet_path);
        if (inlet_path) out.inlet = inlet_of(p);
    }
    return out;
}

}  // namespace sphcast
