// The flow path (analysis/flow_path.hpp) on cavities whose shortest paths are known: a
// straight strip, a U-shaped channel round a wall, and an oblique strip (the 8-neighbour
// steps' excess over the straight line); the front's reach ignores metal cut off from the gate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "sphcast/analysis/flow_path.hpp"

namespace sphcast {
namespace {

using Point = Vec<2, double>;
constexpr double cell = 0.01;

OccupancyGrid<2> grid_of(const std::function<bool(const Point&)>& inside) {
    return OccupancyGrid<2>(Point{{0, 0}}, Point{{1, 1}}, cell, inside);
}

// Marks the cavity cells where `metal` holds as filled at time 0.
void fill(OccupancyGrid<2>& g, const std::function<bool(const Point&)>& metal) {
    std::vector<std::uint8_t> flags(g.cell_count(), 0);
    std::vector<double> times(g.cell_count(), never_filled);
    for (std::size_t c = 0; c < g.cell_count(); ++c)
        if (g.cavity(c) && metal(g.centre(c))) {
            flags[c] = 1;
            times[c] = 0;
        }
    g.restore(flags, times);
}

std::size_t cell_at(const OccupancyGrid<2>& g, double x, double y) { return g.layout().flat(g.layout().cell_of(Point{{x, y}})); }

TEST(FlowPath, StraightStripMeasuresTheDistanceFromTheGate) {
    const auto strip = [](const Point& x) { return x[1] > 0.4 && x[1] < 0.5; };
    const OccupancyGrid<2> g = grid_of(strip);
    const FlowPath<2> path(g, Point{{0, 0.45}});
    for (double x : {0.105, 0.505, 0.905}) EXPECT_NEAR(path.distance(cell_at(g, x, 0.455)), x, 0.5 * cell) << x;
    // The far corners, 0.996 m off in a straight line; 4 diagonal steps cross the strip.
    EXPECT_NEAR(path.length(), 0.95 + 4 * std::sqrt(2.0) * cell + 0.007, 0.5 * cell);
}

TEST(FlowPath, GoesRoundTheWallOfAUChannel) {
    // Lower leg y in (0.1, 0.3), upper leg y in (0.6, 0.8), joined at x in (0.7, 0.9); the wall
    // between the legs runs from x = 0 to 0.7. From the gate at (0, 0.2) to (0.1, 0.7) the
    // shortest path runs to the bend's inner corners (0.7, 0.3) and (0.7, 0.6) and back.
    const auto u = [](const Point& x) {
        return x[0] < 0.9 && ((x[1] > 0.1 && x[1] < 0.3) || (x[1] > 0.6 && x[1] < 0.8) || (x[0] > 0.7 && x[1] > 0.1 && x[1] < 0.8));
    };
    OccupancyGrid<2> g = grid_of(u);
    const FlowPath<2> path(g, Point{{0, 0.2}});
    const double corner1 = std::hypot(0.7, 0.1), across = 0.3, corner2 = std::hypot(0.6, 0.1);
    const double exact = corner1 + across + corner2;  // 1.6154
    const double d = path.distance(cell_at(g, 0.105, 0.705));
    std::printf("U channel: path to the upper leg's end %.4f m, shortest line %.4f m (%+.2f %%)\n", d, exact,
                100 * (d / exact - 1));
    EXPECT_GT(d, exact - cell);        // never through the wall
    EXPECT_LT(d, 1.06 * exact);  // legs at 1 in 7 and 1 in 6 to the axes: +4.8 % in steps
    // The lower leg full and spray in the upper leg: the reach is the lower leg's far end
    // (0.70 m in a straight line, 0.73 m in steps), not the spray's 1.6 m.
    fill(g, [](const Point& x) { return (x[1] < 0.3 && x[0] < 0.7) || (x[1] > 0.6 && x[0] > 0.3 && x[0] < 0.4); });
    const double lower_end = 0.6 + std::sqrt(2.0) * 0.1;
    EXPECT_NEAR(path.reach(g), lower_end, 2 * cell);
}

TEST(FlowPath, ObliqueStepsOverestimateByAtMostEightPerCent) {
    // A strip at 22.5 degrees (the chamfer's worst direction) from the gate at (0.05, 0.05).
    const double a = std::atan(1.0) / 2, cs = std::cos(a), sn = std::sin(a);
    const auto strip = [&](const Point& x) { return std::abs(-sn * (x[0] - 0.05) + cs * (x[1] - 0.05)) < 0.04; };
    const OccupancyGrid<2> g = grid_of(strip);
    const FlowPath<2> path(g, Point{{0.05, 0.05}});
    const Point end{{0.05 + 0.8 * cs, 0.05 + 0.8 * sn}};
    const std::size_t c = cell_at(g, end[0], end[1]);
    const double straight = norm(g.centre(c) - Point{{0.05, 0.05}}), d = path.distance(c);
    std::printf("oblique strip: path %.4f m, straight %.4f m (%+.2f %%)\n", d, straight, 100 * (d / straight - 1));
    EXPECT_GT(d, straight - 1e-12);
    EXPECT_LT(d, 1.09 * straight);
}

TEST(FlowPath, ReachIgnoresMetalCutOffFromTheGate) {
    const auto strip = [](const Point& x) { return x[1] > 0.4 && x[1] < 0.5; };
    OccupancyGrid<2> g = grid_of(strip);
    const FlowPath<2> path(g, Point{{0, 0.45}});
    fill(g, [](const Point& x) { return x[0] > 0.6 && x[0] < 0.7; });  // spray ahead, nothing at the gate
    EXPECT_EQ(path.reach(g), 0.0);
    fill(g, [](const Point& x) { return x[0] < 0.3 || (x[0] > 0.6 && x[0] < 0.7); });
    EXPECT_NEAR(path.reach(g), 0.3, 2 * cell);
}

}  // namespace
}  // namespace sphcast
