// The thermal map (analysis/thermal_map.hpp) on constructed particle sets: lattices of melt
// particles of known temperature and solid fraction fill known regions of a unit box, so
// the temperature at fill, the meeting of two fronts, misruns and the gate's freeze time have
// known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "sphcast/analysis/thermal_map.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

constexpr double dp = 0.05;  // 20 x 20 cells of the unit square
constexpr double h = 1.3 * dp;

using Point = Vec<2, double>;

bool everywhere(const Point&) { return true; }

// Melt on the lattice (i + 1/2) dp of the unit square where `where` holds, with the
// temperature and solid fraction `state` gives it there.
struct Melt {
    std::function<bool(const Point&)> where;
    std::function<std::pair<double, double>(const Point&)> state;
};

Particles<2> melt(const std::vector<Melt>& parts) {
    SolverConfig c;
    c.thermal.enabled = true;
    Particles<2> p = make_particles<2>(c);
    const real rho = 1000, m = real(rho * dp * dp);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j) {
            const Point x{{(i + 0.5) * dp, (j + 0.5) * dp}};
            for (const Melt& part : parts) {
                if (!part.where(x)) continue;
                const std::size_t k = add_fluid_particle<2>(p, Vec<2>{{real(x[0]), real(x[1])}}, Vec<2>{}, m, rho);
                const auto [t, fs] = part.state(x);
                p.fluid.scalar("temperature")[k] = real(t);
                p.fluid.scalar("solid_fraction")[k] = real(fs);
                break;
            }
        }
    return p;
}

Melt at(std::function<bool(const Point&)> where, double t, double fs = 0) {
    return {std::move(where), [=](const Point&) { return std::pair{t, fs}; }};
}

struct Sampled {
    OccupancyGrid<2> grid{Point{{0, 0}}, Point{{1, 1}}, dp, everywhere};
    ThermalMap<2> map;
    explicit Sampled(std::optional<Point> gate = std::nullopt, std::size_t min_front = 8)
        : map(grid, ThermalMapOptions{600, 0.5, min_front}, gate) {}
    void sample(double time, const Particles<2>& p) {
        const std::vector<std::uint8_t> before = grid.metal_flags();
        grid.sample(time, p, h);
        map.sample(time, before, p, h);
    }
    double figure(const std::string& name) const {
        std::map<std::string, double> f;
        map.add_figures(f);
        return f.at(name);
    }
};

// Each cell keeps the temperature of the metal that first filled it, not of later metal.
TEST(ThermalMap, TemperatureAtFillIsThatOfTheFirstMetal) {
    Sampled r;
    r.sample(0.1, melt({at([](const Point& x) { return x[0] < 0.5; }, 650)}));
    r.sample(0.2, melt({at([](const Point& x) { return x[0] < 0.5; }, 610), at(everywhere, 590)}));
    const std::size_t left = r.grid.layout().flat({5, 10}), right = r.grid.layout().flat({15, 10});
    EXPECT_NEAR(r.map.temperature_at_fill()[left], 650, 1e-3);
    EXPECT_NEAR(r.map.temperature_at_fill()[right], 590, 1e-3);
    EXPECT_NEAR(r.figure("lowest_fill_temperature"), 590, 1e-3);
    EXPECT_NEAR(r.figure("filled_above_liquidus"), 0.5, 0.03);  // liquidus 600: the left half
    EXPECT_EQ(r.figure("cold_shuts"), 0);  // one front grew
}

// Fronts from the left (650 degC) and the right (590 degC) close the gap between them: one
// meeting, in the gap's middle, at those temperatures.
TEST(ThermalMap, TwoFrontsMeetWhereTheGapCloses) {
    Sampled r;
    auto left = [](const Point& x) { return x[0] < 0.3; };
    auto right = [](const Point& x) { return x[0] > 0.7; };
    r.sample(0.1, melt({at(left, 650), at(right, 590)}));
    r.sample(0.2, melt({at(left, 650), at(right, 590), at(everywhere, 620)}));
    ASSERT_EQ(r.map.meetings().size(), 1u);
    const FrontMeeting<2>& m = r.map.meetings()[0];
    EXPECT_NEAR(m.centroid[0], 0.5, dp);
    EXPECT_NEAR(m.centroid[1], 0.5, dp);
    EXPECT_EQ(m.time, 0.2);
    EXPECT_NEAR(m.colder(), 620, 15);  // the cells by the meeting hold the gap's 620 degC metal
    EXPECT_NEAR(r.figure("coldest_meeting_x"), 0.5, dp);
    EXPECT_EQ(r.figure("cold_shuts"), 1);
}

// The meeting takes each front's own temperature next to it.
TEST(ThermalMap, MeetingFrontsKeepTheirTemperatures) {
    Sampled r;
    auto left = [](const Point& x) { return x[0] < 0.45; };
    auto right = [](const Point& x) { return x[0] > 0.55; };
    r.sample(0.1, melt({at(left, 650), at(right, 590)}));
    r.sample(0.2, melt({{everywhere, [](const Point& x) { return std::pair{x[0] < 0.5 ? 650.0 : 590.0, 0.0}; }}}));
    ASSERT_EQ(r.map.meetings().size(), 1u);
    const FrontMeeting<2>& m = r.map.meetings()[0];
    EXPECT_NEAR(std::max(m.front_a, m.front_b), 650, 25);
    EXPECT_NEAR(m.colder(), 590, 25);
    EXPECT_LT(m.colder(), std::max(m.front_a, m.front_b) - 30);  // within a kernel of the step, the fronts still differ
}

// Spray: a droplet smaller than min_front_cells joining the melt is no meeting of fronts.
TEST(ThermalMap, ADropletJoiningIsNoMeeting) {
    Sampled r(std::nullopt, 8);
    auto body = [](const Point& x) { return x[0] < 0.4; };
    auto drop = [](const Point& x) { return std::abs(x[0] - 0.6) < 0.05 && std::abs(x[1] - 0.5) < 0.05; };
    r.sample(0.1, melt({at(body, 650), at(drop, 650)}));
    r.sample(0.2, melt({at([](const Point& x) { return x[0] < 0.7; }, 650)}));
    EXPECT_EQ(r.map.meetings().size(), 0u);
}

// Frozen metal (solid fraction 1) round an unfilled region: a misrun, at the region, with the
// time it froze; the same region behind liquid metal is no misrun.
TEST(ThermalMap, UnfilledRegionBehindFrozenMetalIsAMisrun) {
    auto filled = [](const Point& x) { return x[0] < 0.6; };
    {
        Sampled r;
        r.sample(0.1, melt({at(filled, 580, 0.2)}));
        r.sample(0.2, melt({at(filled, 550, 1.0)}));
        r.sample(0.3, melt({at(filled, 540, 1.0)}));
        const std::vector<Misrun<2>> m = r.map.misruns();
        ASSERT_EQ(m.size(), 1u);
        EXPECT_NEAR(m[0].centroid[0], 0.8, dp);
        EXPECT_NEAR(m[0].measure, 0.4, 0.03);
        EXPECT_EQ(m[0].freeze_time, 0.2);
        EXPECT_NEAR(r.figure("misrun_measure"), 0.4, 0.03);
    }
    Sampled liquid;
    liquid.sample(0.1, melt({at(filled, 650, 0.0)}));
    EXPECT_TRUE(liquid.map.misruns().empty());
    EXPECT_EQ(liquid.figure("misruns"), 0);
}

// The gate freezes when the metal of the cells it feeds is past the rigidity fraction; a
// gate on the die's surface, off every cell's centre (here four cells outside the cavity), too.
TEST(ThermalMap, GateFreezesWhenItsMetalIsRigid) {
    for (const Point gate : {Point{{0.025, 0.5}}, Point{{-0.2, 0.5}}}) {
        Sampled r(gate);
        auto all = [](const Point&) { return true; };
        r.sample(0.1, melt({at(all, 600, 0.3)}));
        EXPECT_EQ(r.figure("gate_freeze_time"), -1);
        r.sample(0.2, melt({{all, [](const Point& x) { return std::pair{560.0, x[0] < 0.2 ? 0.8 : 0.3}; }}}));
        EXPECT_EQ(r.figure("gate_freeze_time"), 0.2) << "gate at x = " << gate[0];
    }
}

}  // namespace
}  // namespace sphcast
