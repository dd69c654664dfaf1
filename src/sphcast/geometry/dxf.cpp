#include "sphcast/geometry/dxf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/assemble.hpp"
#include "sphcast/geometry/chain.hpp"
#include "sphcast/geometry/dxf_reader.hpp"
#include "sphcast/geometry/point_text.hpp"
#include "sphcast/geometry/tessellate.hpp"

namespace sphcast {
namespace {

struct Units {
    double metres = 0.001;
    std::string name = "mm";
};

// $INSUNITS codes; 0 (unitless) and a missing header count as millimetres, the die-casting norm.
Units units_of(const std::optional<int>& code) {
    static const std::map<int, Units> known{
        {0, {0.001, "mm"}},      {1, {0.0254, "inch"}}, {2, {0.3048, "foot"}},   {4, {0.001, "mm"}},
        {5, {0.01, "cm"}},       {6, {1.0, "m"}},       {8, {2.54e-8, "microinch"}}, {9, {2.54e-5, "mil"}},
        {10, {0.9144, "yard"}},  {13, {1e-6, "micron"}}, {14, {0.1, "dm"}}};
    if (!code) return {};
    const auto it = known.find(*code);
    if (it == known.end())
        throw InputError("its $INSUNITS header is " + std::to_string(*code) +
                         ", a unit sphcast does not convert; give the scale (metres per drawing unit) explicitly");
    return it->second;
}

Units units_for(const DxfDrawing& d, const DxfOptions& o) {
    if (o.scale < 0 || !std::isfinite(o.scale))
        throw InputError("the scale " + coordinate_text(o.scale) + " is not a positive number of metres per drawing unit");
    if (o.scale > 0) return {o.scale, "drawing units"};
    return units_of(d.insunits);
}

bool same_layer(const std::string& a, const std::string& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](char x, char y) { return std::toupper((unsigned char)x) == std::toupper((unsigned char)y); });
}

bool on_wall_layer(const DxfEntity& e, const DxfOptions& o) {
    if (o.wall_layer == "*") return !same_layer(e.layer, o.inlet_layer);
    return same_layer(e.layer, o.wall_layer);
}

std::string layer_list(const DxfDrawing& d) {
    std::map<std::string, int> count;
    for (const DxfEntity& e : d.entities) ++count[e.layer];
    if (count.empty()) return "the file has no curve entities at all";
    std::string s = "its layers are";
    for (const auto& [layer, n] : count) s += " '" + layer + "' (" + std::to_string(n) + ")";
    return s;
}

// The entity as polyline points in drawing units; `closed`: a loop by itself.
Piece piece_of(const DxfEntity& e, double tol) {
    constexpr double deg = std::numbers::pi / 180;
    Piece p;
    switch (e.type) {
        case DxfEntity::Type::line: p.points = e.points; break;
        case DxfEntity::Type::arc: {
            double sweep = std::fmod(e.angle1 - e.angle0, 360.0);
            if (sweep <= 0) sweep += 360;  // DXF arcs run counter-clockwise from the start angle
            p.points = arc_points(e.centre, e.radius, e.angle0 * deg, sweep * deg, tol);
            break;
        }
        case DxfEntity::Type::circle:
            p.points = arc_points(e.centre, e.radius, 0, 2 * std::numbers::pi, tol);
            p.points.pop_back();
            p.closed = true;
            break;
        case DxfEntity::Type::ellipse: {
            const bool full = std::abs(e.angle1 - e.angle0 - 2 * std::numbers::pi) < 1e-9 || e.angle1 == e.angle0;
            p.points = ellipse_points(e.points[0], e.points[1], e.radius, e.angle0, full ? e.angle0 : e.angle1, tol);
            break;
        }
        case DxfEntity::Type::polyline:
            p.points = bulge_polyline(e.points, e.bulges, e.closed, tol);
            p.closed = e.closed;
            break;
        case DxfEntity::Type::spline: p.points = spline_points(e.spline, tol); break;
        case DxfEntity::Type::unsupported:
            throw InputError("a " + e.name + " on layer '" + e.layer +
                             "' cannot be read as a wall; explode it into lines, arcs and polylines");
    }
    if (e.mirrored)
        for (Vec2d& x : p.points) x[0] = -x[0];
    for (const Vec2d& x : p.points)
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]))
            throw InputError("a " + e.name + " on layer '" + e.layer +
                             "' has coordinates too large to compute with; check its values and the drawing units");
    return p;
}

// Each curve is capped in tessellate.cpp; this caps a file of many such curves.
constexpr std::size_t max_drawing_points = 2000000;

std::vector<Piece> wall_pieces(const DxfDrawing& d, const DxfOptions& o, double tol) {
    std::vector<Piece> pieces;
    std::size_t points = 0;
    for (const DxfEntity& e : d.entities) {
        if (!on_wall_layer(e, o)) continue;
        try {
            pieces.push_back(piece_of(e, tol));
        } catch (const InputError& err) {
            throw InputError(std::string(err.what()) + " (entity " + e.name + " on layer '" + e.layer + "')");
        }
        points += pieces.back().points.size();
        if (points > max_drawing_points)
            throw InputError("the wall entities need more than " + std::to_string(max_drawing_points) +
                             " points at the chord tolerance; check the drawing units or raise the tolerance");
    }
    if (pieces.empty())
        throw InputError("no entities on the wall layer '" + o.wall_layer + "'; " + layer_list(d) +
                         "; set the wall layer to the one holding the die walls, or to '*' for all layers");
    return pieces;
}

// The inlet from the options or the single straight entity on the inlet layer.
std::optional<InletSegment> inlet_segment(const DxfDrawing& d, const DxfOptions& o, double tol) {
    if (o.inlet) return InletSegment{(*o.inlet)[0], (*o.inlet)[1]};
    if (o.wall_layer != "*" && same_layer(o.wall_layer, o.inlet_layer))
        throw InputError("the wall and inlet layers are both '" + o.wall_layer + "'; put the inlet on a layer of its own");
    std::vector<Piece> found;
    for (const DxfEntity& e : d.entities)
        if (same_layer(e.layer, o.inlet_layer)) found.push_back(piece_of(e, tol));
    if (found.empty()) return std::nullopt;
    if (found.size() > 1)
        throw InputError("the inlet layer '" + o.inlet_layer + "' holds " + std::to_string(found.size()) +
                         " entities; it must hold one straight LINE across the gate");
    const auto& p = found.front().points;
    // A POLYLINE without vertices reads as no points at all.
    if (p.size() < 2)
        throw InputError("the entity on the inlet layer '" + o.inlet_layer + "' has " + std::to_string(p.size()) +
                         " points; draw the inlet as one LINE across the gate");
    const InletSegment s{p.front(), p.back()};
    for (const Vec2d& x : p)
        if (found.front().closed || norm(closest_on_segment(x, s.a, s.b) - x) > tol)
            throw InputError("the entity on the inlet layer '" + o.inlet_layer + "' from " + point_text(s.a) +
                             " is not a straight segment; draw the inlet as one LINE across the gate");
    return s;
}

double drawing_size(const std::vector<Piece>& pieces) {
    const double inf = std::numeric_limits<double>::infinity();
    Vec2d lo{{inf, inf}}, hi{{-inf, -inf}};
    for (const Piece& p : pieces)
        for (const Vec2d& x : p.points)
            for (int k = 0; k < 2; ++k) {
                lo[k] = std::min(lo[k], x[k]);
                hi[k] = std::max(hi[k], x[k]);
            }
    return norm(hi - lo);
}

void throw_no_inlet(const Chains& c, const DxfOptions& o) {
    std::string where;
    if (c.open.size() == 1)
        where = "; the walls are open between " + point_text(c.open[0].front()) + " and " +
                point_text(c.open[0].back()) + ", which is where the inlet goes";
    throw InputError("no inlet found: the layer '" + o.inlet_layer +
                     "' has no entities and no inlet segment was given; draw one LINE across the gate on layer '" +
                     o.inlet_layer + "' or give the gate's two end points" + where);
}

Outline2D scaled(Outline2D o, double s) {
    auto scale_all = [s](std::vector<std::vector<Vec2d>>& loops) {
        for (auto& l : loops)
            for (Vec2d& x : l) x *= s;
    };
    scale_all(o.contours);
    scale_all(o.walls);
    if (o.inlet) {
        o.inlet->a *= s;
        o.inlet->b *= s;
        o.inlet->centre *= s;
        o.inlet->width *= s;
    }
    return o;
}

Outline2D outline_in_metres(const DxfDrawing& d, const DxfOptions& o, const Units& u) {
    if (!(o.chord_tolerance > 0))
        throw InputError("the chord tolerance " + coordinate_text(o.chord_tolerance) + " m is not positive");
    const double tol = o.chord_tolerance / u.metres;
    const std::vector<Piece> pieces = wall_pieces(d, o, tol);
    const double join = o.join_tolerance * drawing_size(pieces);
    const auto inlet = inlet_segment(d, o, tol);
    Chains chains = chain_pieces(pieces, join);
    if (!inlet) throw_no_inlet(chains, o);
    return scaled(assemble_outline(std::move(chains), inlet, join), u.metres);
}

}  // namespace

Outline2D read_dxf_outline(const std::filesystem::path& file, const DxfOptions& options) {
    const DxfDrawing drawing = read_dxf_entities(file);
    Units units;
    try {
        units = units_for(drawing, options);
        return outline_in_metres(drawing, options, units);
    } catch (const InputError& e) {
        throw InputError(file.string() + ": " + e.what() + " [coordinates in drawing units, " + units.name + "]");
    }
}

void check_gate_width(const Outline2D& outline, double dp, const std::string& file) {
    if (!outline.inlet) throw InputError(file + ": the outline has no inlet; the geometry needs a gate to fill through");
    const double w = outline.inlet->width;
    const double spacings = w / dp;
    if (spacings >= 3 * (1 - 1e-9)) return;
    throw InputError(file + ": the inlet is " + coordinate_text(w * 1e3) + " mm wide, only " + coordinate_text(spacings) +
                     " particle spacings (" + std::to_string(int(std::floor(spacings + 1e-9))) +
                     " particles across) at dp = " + coordinate_text(dp) +
                     " m; it needs at least 3 across: use dp <= " + coordinate_text(w / 3) + " m or widen the gate");
}

}  // namespace sphcast
