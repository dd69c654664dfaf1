// Wall particles along 2D outlines: a circle (every layer a ring) and the S-channel case (convex
// and concave corners, a core, the inlet duct). Measures spacing within and between layers,
// agreement with the outline's own nearest-wall query, and that fluid cannot slip between.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/dxf.hpp"
#include "sphcast/setup/outline_walls.hpp"

#ifndef SPHCAST_SOURCE_DIR
#error "SPHCAST_SOURCE_DIR must name the source tree (the project's CMake defines it for tests)"
#endif

using namespace sphcast;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double mm = 1e-3;

Outline2D circle_outline(double r, int n) {
    Outline2D o;
    std::vector<Vec2d> loop;
    for (int i = 0; i < n; ++i) loop.push_back(Vec2d{{r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n)}});
    o.contours = {loop};
    o.walls = {loop};
    o.wall_closed = {true};
    return o;
}

Outline2D s_channel() {
    return read_dxf_outline(std::filesystem::path(SPHCAST_SOURCE_DIR) / "cases/geometry/s_channel_2d.dxf");
}

// Brute-force nearest distances; the sets here are a few thousand particles.
double nearest_other(const std::vector<WallParticle2>& w, std::size_t i, bool same_layer_only, double dp) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < w.size(); ++j) {
        if (j == i) continue;
        if (same_layer_only && std::abs(w[j].depth - w[i].depth) > 0.25 * dp) continue;
        best = std::min(best, norm(w[j].position - w[i].position));
    }
    return best;
}

struct Figures {
    double min_gap = 1e9, max_gap_layer0 = 0, min_gap_layer0 = 1e9, worst_leak = 0;
    std::size_t layer0 = 0, inside = 0, depth_mismatch = 0, normal_mismatch = 0, off_layer = 0;
};

// Spacing, placement and consistency with Outline2D::nearest_wall (no duct: the outline's walls
// are all the walls), and the leak check: from every lattice point in the cavity within
// dp / 2 of a wall the nearest wall particle is within 0.75 dp.
Figures measure(const Outline2D& o, const std::vector<WallParticle2>& w, double dp) {
    Figures f;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const WallParticle2& p = w[i];
        f.min_gap = std::min(f.min_gap, nearest_other(w, i, false, dp));
        const WallPoint q = o.nearest_wall(p.position);
        if (std::abs(q.distance - p.depth) > 1e-9 * dp) ++f.depth_mismatch;
        if (norm(q.normal - p.normal) > 1e-9 || std::abs(norm(p.normal) - 1) > 1e-12) ++f.normal_mismatch;
        const double layer = p.depth / dp;
        if (std::abs(layer - std::round(layer)) > 1e-6) ++f.off_layer;
        if (p.depth > 1e-9 * dp && o.inside(p.position)) ++f.inside;
        if (p.depth > 1e-9 * dp) continue;
        ++f.layer0;
        const double g = nearest_other(w, i, true, dp);
        f.max_gap_layer0 = std::max(f.max_gap_layer0, g);
        f.min_gap_layer0 = std::min(f.min_gap_layer0, g);
    }
    const Bounds2D b = o.bounds();
    const double step = dp / 4;
    for (double x = b.lo[0] + step / 2; x < b.hi[0]; x += step)
        for (double y = b.lo[1] + step / 2; y < b.hi[1]; y += step) {
            const Vec2d v{{x, y}};
            if (!o.inside(v) || o.nearest_wall(v).distance > 0.5 * dp) continue;
            double near = std::numeric_limits<double>::infinity();
            for (const auto& p : w) near = std::min(near, norm(p.position - v));
            f.worst_leak = std::max(f.worst_leak, near);
        }
    return f;
}

void expect_good(const Figures& f, double dp) {
    EXPECT_GE(f.min_gap, 0.5 * dp * (1 - 1e-9));
    EXPECT_GE(f.min_gap_layer0, 0.5 * dp * (1 - 1e-9));
    EXPECT_LE(f.max_gap_layer0, dp * (1 + 1e-9));
    EXPECT_LE(f.worst_leak, 0.75 * dp);
    EXPECT_EQ(f.inside, 0u);
    EXPECT_EQ(f.depth_mismatch, 0u);
    EXPECT_EQ(f.normal_mismatch, 0u);
    EXPECT_EQ(f.off_layer, 0u);
}

}  // namespace

TEST(OutlineWalls, CircleRingsAtEveryLayer) {
    const double r = 10 * mm, dp = 0.5 * mm;
    const Outline2D o = circle_outline(r, 720);
    const auto w = place_outline_walls(o, dp, 3, 0);
    const Figures f = measure(o, w, dp);
    expect_good(f, dp);
    std::vector<std::size_t> per_layer(3, 0);
    for (const auto& p : w) {
        const int k = int(std::lround(p.depth / dp));
        ASSERT_GE(k, 0);
        ASSERT_LT(k, 3);
        ++per_layer[k];
        // Rows follow the 720-gon at k dp: between its inner radius and its corners' radius.
        EXPECT_GE(norm(p.position), r * std::cos(pi / 720) + k * dp - 1e-9 * dp);
        EXPECT_LE(norm(p.position), r + k * dp + 1e-9 * dp);
        EXPECT_LT(dot(p.normal, p.position), 0);  // into the disc
    }
    for (int k = 0; k < 3; ++k)  // ceil(ring length / dp) particles, the ring being the offset polygon
        EXPECT_NEAR(double(per_layer[k]), std::ceil(2 * pi * (r + k * dp) / dp), 2.0) << "layer " << k;
    std::cout << "circle r 10 mm, dp 0.5 mm: " << w.size() << " particles, layer 0 spacing "
              << f.min_gap_layer0 / dp << ".." << f.max_gap_layer0 / dp << " dp, closest pair " << f.min_gap / dp
              << " dp, worst leak " << f.worst_leak / dp << " dp\n";
}

TEST(OutlineWalls, SChannelCornersCoreAndInlet) {
    const double dp = 1 * mm;
    const Outline2D o = s_channel();
    const auto w = place_outline_walls(o, dp, 3, 0);
    const Figures f = measure(o, w, dp);
    expect_good(f, dp);
    // The walls' length (perimeter less the 12 mm gate) over dp, about, in layer 0.
    EXPECT_NEAR(double(f.layer0), (o.perimeter() - 12 * mm) / dp, 30);
    // Nothing crosses the gate: no particle strictly between the inlet's ends on x = -20 mm.
    for (const auto& p : w)
        EXPECT_FALSE(std::abs(p.position[0] + 20 * mm) < 1e-9 && p.position[1] > 0.5 * dp && p.position[1] < 12 * mm - 0.5 * dp);
    std::cout << "S-channel, dp 1 mm: " << w.size() << " particles, layer 0 spacing " << f.min_gap_layer0 / dp
              << ".." << f.max_gap_layer0 / dp << " dp, closest pair " << f.min_gap / dp << " dp, worst leak "
              << f.worst_leak / dp << " dp\n";
    EXPECT_EQ(w.size(), place_outline_walls(o, dp, 3, 0).size());
    const auto again = place_outline_walls(o, dp, 3, 0);
    for (std::size_t i = 0; i < w.size(); ++i) ASSERT_EQ(w[i].position, again[i].position);
}

TEST(OutlineWalls, FeedingDuctUpstreamOfTheInlet) {
    const double dp = 1 * mm, duct = 20 * mm;
    const Outline2D o = s_channel();
    const auto w = place_outline_walls(o, dp, 3, duct);
    std::size_t in_duct_walls = 0, inside_duct = 0;
    double min_gap = 1e9;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const Vec2d& x = w[i].position;
        min_gap = std::min(min_gap, nearest_other(w, i, false, dp));
        if (x[0] >= -20 * mm - 1e-9) continue;
        EXPECT_GE(x[0], -40 * mm - 1e-9);
        const bool lower = x[1] <= 1e-9, upper = x[1] >= 12 * mm - 1e-9;
        EXPECT_TRUE(lower || upper) << x[0] << " " << x[1];
        if (!lower && !upper) ++inside_duct;
        ++in_duct_walls;
        // Rows below y = 0 and above y = 12 mm, normals across the duct towards its axis.
        EXPECT_NEAR(w[i].normal[1], lower ? 1 : -1, 1e-9);
        EXPECT_NEAR(w[i].depth, lower ? -x[1] : x[1] - 12 * mm, 1e-9);
    }
    EXPECT_EQ(inside_duct, 0u);
    EXPECT_NEAR(double(in_duct_walls), 2 * 3 * 20, 6);  // two walls, three rows, 20 mm at 1 mm
    EXPECT_GE(min_gap, 0.5 * dp * (1 - 1e-9));
}

TEST(OutlineWalls, RejectsBadArguments) {
    const Outline2D c = circle_outline(10 * mm, 64);
    EXPECT_THROW(place_outline_walls(c, 0, 3, 0), InputError);
    EXPECT_THROW(place_outline_walls(c, 1 * mm, 0, 0), InputError);
    EXPECT_THROW(place_outline_walls(c, 1 * mm, 3, 5 * mm), InputError);  // a duct needs an inlet
}
