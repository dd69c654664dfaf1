#pragma once
// Offset curves of wall paths: the curve a fixed distance behind the wall (to the right of
// the path, away from the cavity), and the parts of a curve where a test holds.
#include <functional>
#include <vector>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

struct Polyline2 {
    std::vector<Vec2d> points;
    bool closed = false;  // first point not repeated
};

// The path moved by h to its right: edges shifted, convex corners (left turns) filled with
// arcs of radius h sampled at most `arc_step` apart, concave ones mitred. Where the offset
// folds over (features smaller than h) the result still holds the folded parts; callers
// drop them with kept_parts. h = 0 returns the path itself.
Polyline2 raw_offset(const Polyline2& path, double h, double arc_step);

// The maximal parts of `line` where keep(x) holds, probed at most `step` apart and with
// each end located by bisection between a kept and a dropped probe.
std::vector<Polyline2> kept_parts(const Polyline2& line, double step, const std::function<bool(const Vec2d&)>& keep);

}  // namespace sphcast
