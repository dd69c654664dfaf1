// 2D die outlines from DXF: small drawings written here by hand (group code / value text)
// whose area and perimeter are known in closed form, the project's S-channel case, and one
// drawing per input error, whose message must quote the offending coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/dxf.hpp"

#ifndef SPHCAST_SOURCE_DIR
#error "SPHCAST_SOURCE_DIR must name the source tree (the project's CMake defines it for tests)"
#endif

#include "../support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace sphcast;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double mm = 1e-3;

const fs::path s_channel = fs::path(SPHCAST_SOURCE_DIR) / "cases/geometry/s_channel_2d.dxf";

// A fresh folder per test, removed afterwards.
using test::TempDir;

struct ControlPoint {
    double x, y, w = 1;
};

// An ASCII DXF drawing, entity by entity.
class DxfText {
public:
    DxfText& units(int code) { units_ = code; return *this; }
    DxfText& line(const std::string& layer, double x1, double y1, double x2, double y2) {
        start("LINE", layer);
        pair(10, x1); pair(20, y1); pair(30, 0); pair(11, x2); pair(21, y2); pair(31, 0);
        return *this;
    }
    DxfText& arc(const std::string& layer, double cx, double cy, double r, double a0, double a1) {
        start("ARC", layer);
        pair(10, cx); pair(20, cy); pair(30, 0); pair(40, r); pair(50, a0); pair(51, a1);
        return *this;
    }
    // An arc drawn in a mirrored object coordinate system (extrusion 0 0 -1): world x = -x.
    DxfText& mirrored_arc(const std::string& layer, double cx, double cy, double r, double a0, double a1) {
        start("ARC", layer);
        pair(10, cx); pair(20, cy); pair(30, 0); pair(40, r); pair(210, 0); pair(220, 0); pair(230, -1);
        pair(50, a0); pair(51, a1);
        return *this;
    }
    DxfText& circle(const std::string& layer, double cx, double cy, double r) {
        start("CIRCLE", layer);
        pair(10, cx); pair(20, cy); pair(30, 0); pair(40, r);
        return *this;
    }
    // Vertices as x, y, bulge.
    DxfText& lwpolyline(const std::string& layer, const std::vector<std::array<double, 3>>& v, bool closed) {
        start("LWPOLYLINE", layer);
        pair(90, int(v.size())); pair(70, closed ? 1 : 0);
        for (const auto& p : v) {
            pair(10, p[0]); pair(20, p[1]);
            if (p[2] != 0) pair(42, p[2]);
        }
        return *this;
    }
    // The older POLYLINE / VERTEX / SEQEND form.
    DxfText& polyline(const std::string& layer, const std::vector<std::array<double, 3>>& v, bool closed) {
        start("POLYLINE", layer);
        pair(66, 1); pair(10, 0); pair(20, 0); pair(30, 0); pair(70, closed ? 1 : 0);
        for (const auto& p : v) {
            start("VERTEX", layer);
            pair(10, p[0]); pair(20, p[1]); pair(30, 0);
            if (p[2] != 0) pair(42, p[2]);
        }
        start("SEQEND", layer);
        return *this;
    }
    DxfText& spline(const std::string& layer, int degree, const std::vector<double>& knots,
                    const std::vector<ControlPoint>& ctrl, int flags = 8) {
        start("SPLINE", layer);
        pair(70, flags); pair(71, degree); pair(72, int(knots.size())); pair(73, int(ctrl.size())); pair(74, 0);
        for (double k : knots) pair(40, k);
        // Rational splines carry a weight for every control point, as CAD programs write them.
        const bool rational = std::any_of(ctrl.begin(), ctrl.end(), [](const ControlPoint& c) { return c.w != 1; });
        for (const auto& c : ctrl) {
            pair(10, c.x); pair(20, c.y); pair(30, 0);
            if (rational) pair(41, c.w);
        }
        return *this;
    }
    DxfText& fit_spline(const std::string& layer, const std::vector<std::array<double, 2>>& fit,
                        std::array<double, 2> t0, std::array<double, 2> t1) {
        start("SPLINE", layer);
        pair(70, 8); pair(71, 3); pair(72, 0); pair(73, 0); pair(74, int(fit.size()));
        pair(12, t0[0]); pair(22, t0[1]); pair(32, 0); pair(13, t1[0]); pair(23, t1[1]); pair(33, 0);
        for (const auto& f : fit) { pair(11, f[0]); pair(21, f[1]); pair(31, 0); }
        return *this;
    }

    fs::path write(const fs::path& file) const {
        std::ofstream out(file);
        if (units_ >= 0) out << "  0\nSECTION\n  2\nHEADER\n  9\n$INSUNITS\n 70\n" << units_ << "\n  0\nENDSEC\n";
        out << "  0\nSECTION\n  2\nENTITIES\n" << body_.str() << "  0\nENDSEC\n  0\nEOF\n";
        return file;
    }

private:
    void start(const char* type, const std::string& layer) { pair(0, type); pair(8, layer); }
    template <typename T>
    void pair(int code, const T& value) { body_ << code << "\n" << value << "\n"; }

    int units_ = -1;
    std::ostringstream body_;
};

// A square 0..50 drawn with lines, the gate on its left side from y = 20 to 30.
DxfText gated_square() {
    DxfText d;
    d.line("WALL", 0, 30, 0, 50).line("WALL", 0, 50, 50, 50).line("WALL", 50, 50, 50, 0);
    d.line("WALL", 50, 0, 0, 0).line("WALL", 0, 0, 0, 20);
    return d;
}

std::string error_of(const fs::path& file, const DxfOptions& o = {}) {
    try {
        read_dxf_outline(file, o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void expect_contains(const std::string& text, const std::vector<std::string>& parts) {
    for (const auto& p : parts) EXPECT_NE(text.find(p), std::string::npos) << "missing '" << p << "' in: " << text;
}

}  // namespace

// Outer boundary: bottom line, a semicircular ARC on the right, a top LWPOLYLINE with a
// bulge-0.5 arc, the left side with the gate. Holes: a CIRCLE and a closed stadium
// LWPOLYLINE made of two bulge-1 (semicircle) edges.
TEST(DxfRead, LinesArcsAndBulgesGiveAnalyticAreaAndPerimeter) {
    TempDir dir;
    DxfText d;
    d.line("WALL", 0, 0, 100, 0).arc("WALL", 100, 20, 20, -90, 90);
    d.lwpolyline("WALL", {{100, 40, 0}, {60, 40, 0.5}, {20, 40, 0}, {0, 40, 0}}, false);
    d.line("WALL", 0, 40, 0, 25).line("INLET", 0, 25, 0, 15).line("WALL", 0, 15, 0, 0);
    d.circle("WALL", 40, 20, 5);
    d.lwpolyline("WALL", {{70, 15, 0}, {80, 15, 1}, {80, 25, 0}, {70, 25, 1}}, true);
    DxfOptions o;
    o.chord_tolerance = 1e-8;
    const Outline2D out = read_dxf_outline(d.write(dir / "shape.dxf"), o);

    const double theta = 4 * std::atan(0.5);           // included angle of the bulged edge
    const double r = 40 / (2 * std::sin(theta / 2));    // its radius (chord 40)
    const double segment = 0.5 * r * r * (theta - std::sin(theta));
    const double area = 100 * 40 + 200 * pi + segment - 25 * pi - (100 + 25 * pi);
    const double perimeter = 100 + 20 * pi + 40 + r * theta + 20 + 40 + 10 * pi + 20 + 10 * pi;
    EXPECT_NEAR(out.area() / (area * mm * mm), 1.0, 1e-4);
    EXPECT_NEAR(out.perimeter() / (perimeter * mm), 1.0, 1e-4);

    ASSERT_EQ(out.contours.size(), 3u);
    EXPECT_GT(signed_area(out.contours[0]), 0);  // outer loop counter-clockwise
    EXPECT_LT(signed_area(out.contours[1]), 0);  // holes clockwise
    EXPECT_LT(signed_area(out.contours[2]), 0);
    EXPECT_EQ(out.wall_closed, (std::vector<bool>{false, true, true}));
    ASSERT_TRUE(out.inlet);
    EXPECT_NEAR(out.inlet->width, 10 * mm, 1e-12);
    EXPECT_NEAR(out.inlet->normal[0], 1, 1e-12);
    EXPECT_NEAR(out.inlet->centre[1], 20 * mm, 1e-12);
    EXPECT_TRUE(out.inside(Vec2d{{10 * mm, 20 * mm}}));
    EXPECT_FALSE(out.inside(Vec2d{{40 * mm, 20 * mm}}));  // in the circular core
    EXPECT_TRUE(out.inside(Vec2d{{40 * mm, 45 * mm}}));   // under the bulge
    const Bounds2D b = out.bounds();
    // Polyline vertices lie on the curves, so the box is short of the arcs' extremes by at
    // most the chord tolerance.
    EXPECT_NEAR(b.hi[0], 120 * mm, 1.01e-8);
    EXPECT_NEAR(b.hi[1], (40 + r - r * std::cos(theta / 2)) * mm, 1.01e-8);
}

// A half disc of radius 10 whose arc is an exact rational quadratic NURBS (weights sqrt(2)/2),
// and a region under a cubic Bezier whose area is 300 exactly.
TEST(DxfRead, SplinesGiveAnalyticArea) {
    TempDir dir;
    const double w = std::sqrt(0.5);
    DxfText half;
    half.line("WALL", -10, 0, -2, 0).line("INLET", -2, 0, 2, 0).line("WALL", 2, 0, 10, 0);
    half.spline("WALL", 2, {0, 0, 0, 0.5, 0.5, 1, 1, 1},
                {{10, 0}, {10, 10, w}, {0, 10}, {-10, 10, w}, {-10, 0}});
    DxfOptions o;
    o.chord_tolerance = 1e-8;
    const Outline2D disc = read_dxf_outline(half.write(dir / "half.dxf"), o);
    EXPECT_NEAR(disc.area() / (50 * pi * mm * mm), 1.0, 1e-4);
    EXPECT_NEAR(disc.perimeter() / ((10 * pi + 20) * mm), 1.0, 1e-4);
    ASSERT_TRUE(disc.inlet);
    EXPECT_NEAR(disc.inlet->normal[1], 1, 1e-12);
    EXPECT_NEAR(disc.bounds().hi[1], 10 * mm, 1.01e-8);  // the weights make it a circle, not a parabola

    // x(t) is linear (control x evenly spaced), so the area is 30 times the mean of y's
    // control values (10 + 20 + 0 + 10) / 4.
    DxfText bez;
    bez.line("WALL", 0, 10, 0, 0).line("WALL", 0, 0, 12, 0).line("INLET", 12, 0, 18, 0).line("WALL", 18, 0, 30, 0);
    bez.line("WALL", 30, 0, 30, 10).spline("WALL", 3, {0, 0, 0, 0, 1, 1, 1, 1}, {{30, 10}, {20, 20}, {10, 0}, {0, 10}});
    const Outline2D under = read_dxf_outline(bez.write(dir / "bezier.dxf"), o);
    EXPECT_NEAR(under.area() / (300 * mm * mm), 1.0, 1e-6);

    // Fit points on the same half circle, end tangents given: the cubic interpolant is close.
    DxfText fit;
    fit.line("WALL", -10, 0, -2, 0).line("INLET", -2, 0, 2, 0).line("WALL", 2, 0, 10, 0);
    std::vector<std::array<double, 2>> pts;
    for (int i = 0; i <= 16; ++i) pts.push_back({10 * std::cos(pi * i / 16), 10 * std::sin(pi * i / 16)});
    fit.fit_spline("WALL", pts, {0, 1}, {0, -1});
    const Outline2D fitted = read_dxf_outline(fit.write(dir / "fit.dxf"), o);
    EXPECT_NEAR(fitted.area() / (50 * pi * mm * mm), 1.0, 1e-4);
}

// The S-channel by hand from its entities (mm): inlet duct 20 x 12, lower and middle bands
// 140 x 30 each, the left link 30 x 15, the upper band 170 x 30, and the half annulus of radii
// 37.5 and 7.5 round the core's tip: 240 + 4200 + 4200 + 450 + 5100 + 675 pi.
TEST(DxfRead, SChannelAreaPerimeterAndInlet) {
    const double area = (14190 + 675 * pi) * mm * mm;
    const double perimeter = (1030 + 45 * pi) * mm;
    const Outline2D out = read_dxf_outline(s_channel);
    EXPECT_NEAR(out.area() / area, 1.0, 1e-4);
    EXPECT_NEAR(out.perimeter() / perimeter, 1.0, 1e-4);
    DxfOptions fine;
    fine.chord_tolerance = 1e-8;
    const Outline2D f = read_dxf_outline(s_channel, fine);
    EXPECT_NEAR(f.area() / area, 1.0, 1e-6);
    EXPECT_NEAR(f.perimeter() / perimeter, 1.0, 1e-6);

    ASSERT_TRUE(out.inlet);
    EXPECT_NEAR(out.inlet->width, 12 * mm, 1e-12);
    EXPECT_NEAR(out.inlet->normal[0], 1, 1e-12);
    EXPECT_NEAR(out.inlet->normal[1], 0, 1e-12);
    EXPECT_NEAR(out.inlet->centre[0], -20 * mm, 1e-12);
    EXPECT_NEAR(out.inlet->centre[1], 6 * mm, 1e-12);
    ASSERT_EQ(out.contours.size(), 1u);
    EXPECT_EQ(out.wall_closed, std::vector<bool>{false});
    EXPECT_EQ(out.walls[0].front(), out.inlet->b);
    EXPECT_EQ(out.walls[0].back(), out.inlet->a);
    const Bounds2D b = out.bounds();
    EXPECT_NEAR(b.lo[0], -20 * mm, 1e-12);
    EXPECT_NEAR(b.hi[0], 177.5 * mm, 1.01e-5);  // within the default chord tolerance
    EXPECT_NEAR(b.hi[1], 120 * mm, 1e-12);
    EXPECT_TRUE(out.inside(Vec2d{{-10 * mm, 6 * mm}}));
    EXPECT_FALSE(out.inside(Vec2d{{100 * mm, 37.5 * mm}}));  // in the core
    EXPECT_TRUE(out.inside(Vec2d{{160 * mm, 37.5 * mm}}));   // round the bend

    const WallPoint w = out.nearest_wall(Vec2d{{100 * mm, 3 * mm}});
    EXPECT_NEAR(w.distance, 3 * mm, 1e-12);
    EXPECT_NEAR(w.normal[1], 1, 1e-12);
    const WallPoint bend = out.nearest_wall(Vec2d{{160 * mm, 37.5 * mm}});  // 20 from the outer arc
    EXPECT_NEAR(bend.distance, 12.5 * mm, 0.011 * mm);  // within the chord tolerance
    EXPECT_NEAR(bend.normal[0], 1, 2e-3);  // from the core's tip (r 7.5) into the cavity
}

// A 40 x 20 slot with semicircular ends (area 800 + 100 pi): the right end a mirrored ARC, the
// left end and bottom an old-style POLYLINE with a bulge, the gate on the top.
TEST(DxfRead, PolylineAndMirroredArc) {
    TempDir dir;
    DxfText d;
    d.polyline("WALL", {{40, 20, 0}, {0, 20, 1}, {0, 0, 0}, {40, 0, 0}}, false);
    d.mirrored_arc("WALL", -40, 10, 10, 90, 270);  // mirrored: centre (40, 10), through (50, 10)
    DxfOptions o;
    o.chord_tolerance = 1e-8;
    const Outline2D out = read_dxf_outline(d.line("INLET", 0, 20, 40, 20).write(dir / "slot.dxf"), o);
    EXPECT_NEAR(out.area() / ((800 + 100 * pi) * mm * mm), 1.0, 1e-4);
    EXPECT_NEAR(out.perimeter() / ((80 + 20 * pi) * mm), 1.0, 1e-4);
    EXPECT_NEAR(out.bounds().hi[0], 50 * mm, 1.01e-8);
    EXPECT_NEAR(out.bounds().lo[0], -10 * mm, 1.01e-8);
    ASSERT_TRUE(out.inlet);
    EXPECT_NEAR(out.inlet->normal[1], -1, 1e-12);  // the gate on top feeds downwards
}

TEST(DxfRead, UnitsLayersAndExplicitInlet) {
    TempDir dir;
    const Outline2D inch = read_dxf_outline(gated_square().line("INLET", 0, 20, 0, 30).units(1).write(dir / "in.dxf"));
    EXPECT_NEAR(inch.area(), 2500 * 0.0254 * 0.0254, 1e-12);
    const Outline2D metre = read_dxf_outline(gated_square().line("INLET", 0, 20, 0, 30).units(6).write(dir / "m.dxf"));
    EXPECT_NEAR(metre.area(), 2500, 1e-9);
    DxfOptions scaled;
    scaled.scale = 0.01;
    EXPECT_NEAR(read_dxf_outline(dir / "m.dxf", scaled).area(), 0.25, 1e-12);

    DxfText other;
    other.line("WALL", 0, 30, 0, 50).line("WALL", 0, 50, 50, 50).line("RIM", 50, 50, 50, 0);
    other.line("0", 50, 0, 0, 0).line("WALL", 0, 0, 0, 20).line("GATE", 0, 20, 0, 30);
    DxfOptions any;
    any.wall_layer = "*";
    any.inlet_layer = "gate";  // layer names compare without case
    const Outline2D all = read_dxf_outline(other.write(dir / "layers.dxf"), any);
    EXPECT_NEAR(all.area(), 2500 * mm * mm, 1e-12);

    DxfOptions given;
    given.inlet = std::array<Vec2d, 2>{Vec2d{{0, 30}}, Vec2d{{0, 20}}};
    const Outline2D explicit_gate = read_dxf_outline(gated_square().write(dir / "nogate.dxf"), given);
    ASSERT_TRUE(explicit_gate.inlet);
    EXPECT_NEAR(explicit_gate.inlet->width, 10 * mm, 1e-12);
    EXPECT_NEAR(explicit_gate.inlet->normal[0], 1, 1e-12);

    // The walls drawn closed across the gate: the inlet takes the straight stretch out.
    DxfText closed;
    closed.lwpolyline("WALL", {{0, 0, 0}, {50, 0, 0}, {50, 50, 0}, {0, 50, 0}}, true).line("INLET", 0, 30, 0, 20);
    const Outline2D cut = read_dxf_outline(closed.write(dir / "closed.dxf"));
    EXPECT_NEAR(cut.area(), 2500 * mm * mm, 1e-12);
    EXPECT_EQ(cut.wall_closed, std::vector<bool>{false});
    double wall_length = 0;
    for (std::size_t i = 0; i + 1 < cut.walls[0].size(); ++i) wall_length += norm(cut.walls[0][i + 1] - cut.walls[0][i]);
    EXPECT_NEAR(wall_length, 190 * mm, 1e-12);
}

TEST(DxfErrors, FileProblems) {
    TempDir dir;
    expect_contains(error_of(dir / "absent.dxf"), {"absent.dxf", "cannot open"});
    std::ofstream(dir / "notes.dxf") << "this is a text file\n";
    expect_contains(error_of(dir / "notes.dxf"), {"notes.dxf", "not a DXF file"});
    DxfText elsewhere;
    elsewhere.line("OTHER", 0, 0, 1, 0);
    expect_contains(error_of(elsewhere.write(dir / "layer.dxf")),
                    {"layer.dxf", "no entities on the wall layer 'WALL'", "'OTHER' (1)"});
    expect_contains(error_of(gated_square().units(3).write(dir / "miles.dxf")), {"$INSUNITS", "3"});
}

TEST(DxfErrors, OpenContourNamesTheDanglingEnds) {
    TempDir dir;
    DxfText d;
    d.line("WALL", 0, 30, 0, 50).line("WALL", 0, 50, 50, 50).line("WALL", 50, 50, 50, 0);
    d.line("WALL", 50, 0, 5, 0).line("WALL", 0, 5, 0, 20).line("INLET", 0, 20, 0, 30);  // gap (5,0)-(0,5)
    expect_contains(error_of(d.write(dir / "open.dxf")), {"open.dxf", "open contour", "(5, 0)", "(0, 5)", "mm"});
}

TEST(DxfErrors, CrossingsNameThePoint) {
    TempDir dir;
    DxfText bow;  // edges (0,0)-(40,40) and (40,0)-(0,40) cross at (20,20)
    bow.line("WALL", 0, 0, 40, 40).line("WALL", 40, 40, 40, 0).line("WALL", 40, 0, 0, 40).line("INLET", 0, 40, 0, 0);
    expect_contains(error_of(bow.write(dir / "bow.dxf")), {"crosses or touches itself", "(20, 20)"});

    DxfText two = gated_square();  // a core poking through the top wall at x = 20 and 30
    two.line("INLET", 0, 20, 0, 30).lwpolyline("WALL", {{20, 45, 0}, {30, 45, 0}, {30, 55, 0}, {20, 55, 0}}, true);
    expect_contains(error_of(two.write(dir / "two.dxf")), {"two contours cross", "(20, 50)"});
}

TEST(DxfErrors, InletProblems) {
    TempDir dir;
    const std::string off = error_of(gated_square().line("INLET", -5, 20, -5, 30).write(dir / "off.dxf"));
    expect_contains(off, {"off.dxf", "not on the outline", "(-5, 20)", "(0, 20)", "5 away"});

    const std::string none = error_of(gated_square().write(dir / "none.dxf"));
    expect_contains(none, {"no inlet found", "'INLET'", "(0, 20)", "(0, 30)"});

    DxfText two = gated_square();
    two.line("INLET", 0, 20, 0, 30).line("INLET", 0, 20, 0, 25);
    expect_contains(error_of(two.write(dir / "two.dxf")), {"holds 2 entities"});

    DxfText bent;  // a closed square with the "inlet" across a corner
    bent.lwpolyline("WALL", {{0, 0, 0}, {50, 0, 0}, {50, 50, 0}, {0, 50, 0}}, true).line("INLET", 0, 10, 10, 0);
    expect_contains(error_of(bent.write(dir / "bent.dxf")), {"(0, 10)", "(10, 0)", "not that straight segment"});
}

TEST(DxfErrors, GateNarrowerThanThreeSpacings) {
    const Outline2D out = read_dxf_outline(s_channel);
    EXPECT_NO_THROW(check_gate_width(out, 4 * mm, "s.dxf"));  // exactly 3 across
    try {
        check_gate_width(out, 5 * mm, "s.dxf");
        ADD_FAILURE() << "a 12 mm gate at dp = 5 mm passed";
    } catch (const InputError& e) {
        expect_contains(e.what(), {"s.dxf", "12 mm", "2.4 particle spacings", "2 particles across", "0.005", "0.004"});
    }
}
