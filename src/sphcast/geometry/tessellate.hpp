#pragma once
// Curves to polylines whose chords stay within `tol` (the sagitta) of the exact curve. Points
// lie on the curve, so the ends meet the neighbouring entities exactly. Units are the caller's.
#include <optional>
#include <vector>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

// Arc from angle a0 (radians) sweeping `sweep` (positive counter-clockwise), start included.
std::vector<Vec2d> arc_points(const Vec2d& centre, double radius, double a0, double sweep, double tol);

// Elliptical arc c + M cos t + m sin t with m the major axis M turned left and scaled by
// `ratio`, from parameter t0 counter-clockwise to t1 (radians), start included.
std::vector<Vec2d> ellipse_points(const Vec2d& centre, const Vec2d& major, double ratio, double t0, double t1,
                                  double tol);

// A polyline whose vertex i carries bulge[i] = tan(included angle / 4) of its edge to vertex
// i + 1 (positive: counter-clockwise arc). Closed: the last vertex's bulge closes the loop and
// the first point is not repeated.
std::vector<Vec2d> bulge_polyline(const std::vector<Vec2d>& vertices, const std::vector<double>& bulge,
                                  bool closed, double tol);

// A DXF SPLINE: a NURBS from degree, knots, control points and weights (weights may be empty:
// all 1), or, when there are no control points, a cubic through the fit points.
struct SplineDef {
    int degree = 3;
    std::vector<double> knots;
    std::vector<Vec2d> control;
    std::vector<double> weights;
    std::vector<Vec2d> fit;
    std::optional<Vec2d> start_tangent, end_tangent;  // only used with fit points
    bool closed = false;
};

// Throws InputError (no file name; the reader adds it) when the definition is inconsistent.
std::vector<Vec2d> spline_points(const SplineDef& s, double tol);

}  // namespace sphcast
