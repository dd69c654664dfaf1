#pragma once
// A 2D die cavity as polygons in metres: the closed boundary loops, the wall paths (the
// loops less the inlet), the inlet, and the geometric queries the particle set-up needs.
#include <cstddef>
#include <optional>
#include <vector>

#include "sphcast/core/vec.hpp"

namespace sphcast {

inline double cross(const Vec2d& a, const Vec2d& b) { return a[0] * b[1] - a[1] * b[0]; }
// Left perpendicular: for a boundary traversed with the cavity on the left, it points inwards.
inline Vec2d left_normal(const Vec2d& d) { return Vec2d{{-d[1], d[0]}}; }

// The gate: the straight boundary segment through which metal enters. a -> b runs along the
// contour direction (cavity on the left), so `normal` is the left perpendicular of b - a.
struct Inlet2D {
    Vec2d a, b, centre;
    double width = 0;
    Vec2d normal;  // unit, pointing into the cavity
};

struct WallPoint {
    Vec2d point;          // closest point on the walls
    double distance = 0;  // from the query point to `point`
    Vec2d normal;         // unit wall normal at `point`, pointing into the cavity
    std::size_t wall = 0; // index into Outline2D::walls
};

struct Bounds2D {
    Vec2d lo, hi;
};

struct Outline2D {
    // Closed loops (first point not repeated) with the cavity on the left: outer loops
    // counter-clockwise, holes clockwise. The loop holding the inlet starts at inlet->b and
    // ends at inlet->a; its closing edge a -> b is the inlet.
    std::vector<std::vector<Vec2d>> contours;
    // Wall paths with the cavity on the left: the inlet loop as an open path from inlet->b
    // round to inlet->a, and every other loop closed (wall_closed[i] true, first point not
    // repeated).
    std::vector<std::vector<Vec2d>> walls;
    std::vector<bool> wall_closed;
    std::optional<Inlet2D> inlet;

    double area() const;       // cavity area, holes subtracted
    double perimeter() const;  // length of all contours, inlet included
    bool inside(const Vec2d& x) const;  // even-odd rule over all contours
    WallPoint nearest_wall(const Vec2d& x) const;
    Bounds2D bounds() const;
};

// Closest point to x on segment [a, b].
Vec2d closest_on_segment(const Vec2d& x, const Vec2d& a, const Vec2d& b);

// Signed shoelace area of a closed loop: positive when counter-clockwise.
double signed_area(const std::vector<Vec2d>& loop);

// Whether x is inside the closed loop (crossing-number test).
bool inside_loop(const std::vector<Vec2d>& loop, const Vec2d& x);

// Closest point on one wall path (open or closed) with its into-cavity normal; walls with
// fewer than two points are skipped by the caller.
WallPoint nearest_on_path(const std::vector<Vec2d>& path, bool closed, const Vec2d& x);

}  // namespace sphcast
