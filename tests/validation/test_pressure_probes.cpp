// Pressure probes (output.probes) as a user places sensors: in the hydrostatic tank they read
// rho0 g (H - y), and in a 2D dam break whose front runs into the tank's far wall the probe on
// that wall peaks when the front, timed by the probes along the floor, gets there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/analysis/pressure_probe.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace {

using namespace sphcast;

struct ProbedRun {
    Case c;
    std::shared_ptr<PressureProbes<2>> probes;
    std::unique_ptr<Simulation<2>> sim;
};

ProbedRun probed_run(const std::string& name, const std::vector<Vec<2>>& points, std::vector<std::string> sets = {}) {
    ProbedRun r{read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/" + name + ".yaml", sets), nullptr, nullptr};
    r.probes = std::make_shared<PressureProbes<2>>(points, real(r.c.h()));
    Setup<2> s = build_box_setup<2>(r.c);
    r.sim = std::make_unique<Simulation<2>>(solver_config_of(r.c), std::move(s.particles), s.domain, std::nullopt,
                                            Models<2>{r.probes});
    while (r.sim->time() < r.c.end_time * (1 - 1e-12)) r.sim->step(r.c.end_time);
    return r;
}

// Probes up the middle of the 2D tank and at the bottom row, averaged over the last 0.2 s:
// within 2 % of rho0 g H of rho0 g (H - y), H from the column's mass as in the validation.
TEST(PressureProbes, HydrostaticTankReadsRhoGDepth) {
    const double dp = 0.0025, W = 0.1;
    std::vector<Vec<2>> points;
    for (double y : {dp, 0.02, 0.04, 0.06, 0.08}) points.push_back({real(W / 2), real(y)});
    points.push_back({real(dp), real(0.03)});  // the column next to the left wall
    const ProbedRun r = probed_run("hydrostatic_2d", points);
    const double rho0 = r.c.density, g = r.c.gravity_magnitude();
    const double H = column_height<2>(r.sim->particles().fluid, rho0, r.c.wall_boxes.at(0), dp), surface = 0.5 * dp + H;
    const auto& rows = r.probes->rows();
    for (std::size_t k = 0; k < points.size(); ++k) {
        double sum = 0;
        int n = 0;
        for (const auto& row : rows)
            if (row[0] >= r.c.end_time - 0.2) { sum += row[1 + k]; ++n; }
        const double expected = rho0 * g * (surface - points[k][1]);
        std::printf("probe at (%.4f, %.4f): %.1f Pa against %.1f Pa (%+.2f %% of rho0 g H)\n", points[k][0], points[k][1], sum / n,
                    expected, 100 * (sum / n - expected) / (rho0 * g * H));
        EXPECT_NEAR(sum / n, expected, 0.02 * rho0 * g * H) << "probe " << k;
    }
}

// The dam break of cases/dam_break_2d.yaml run on to 0.3 s: its front reaches the far wall
// (x = 6a) at about 0.2 s. The floor probes (y = dp) first read melt when the front comes
// within a kernel support r = 2h of them; the front speed fitted to those times predicts when
// the front reaches the wall, and the wall probe's pressure peak must come within 5 % of it.
void expect_impact_when_the_front_arrives(const std::string& scheme) {
    const double a = 0.05715, L = 6 * a;
    const Case c = read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/dam_break_2d.yaml", {"numerics.scheme=" + scheme});
    const double dp = c.spacing, reach = 2 * c.h();  // the probes' reach: a kernel support
    std::vector<Vec<2>> points;
    const std::vector<double> floor_x = {3.0 * a, 3.5 * a, 4.0 * a, 4.5 * a, 5.0 * a};
    for (double x : floor_x) points.push_back({real(x), real(dp)});
    points.push_back({real(L - dp), real(dp)});
    const ProbedRun r = probed_run("dam_break_2d", points, {"time.end=0.3", "validation.type=none", "numerics.scheme=" + scheme});
    const auto& rows = r.probes->rows();
    std::vector<double> arrival(floor_x.size(), -1);
    double peak = 0, peak_time = -1;
    for (const auto& row : rows) {
        for (std::size_t k = 0; k < floor_x.size(); ++k)
            if (arrival[k] < 0 && !std::isnan(row[1 + k])) arrival[k] = row[0];
        const double wall = row[1 + floor_x.size()];
        if (!std::isnan(wall) && wall > peak) { peak = wall; peak_time = row[0]; }
    }
    // Rise: the last time before the peak the wall probe read under a tenth of the peak.
    double rise_from = -1;
    for (const auto& row : rows) {
        const double wall = row[1 + floor_x.size()];
        if (row[0] < peak_time && (std::isnan(wall) || wall < 0.1 * peak)) rise_from = row[0];
    }
    double mx = 0, mt = 0, sxx = 0, sxt = 0;
    const double n = double(floor_x.size());
    for (std::size_t k = 0; k < floor_x.size(); ++k) {
        ASSERT_GT(arrival[k], 0) << "the front never reached x = " << floor_x[k];
        mx += floor_x[k] / n;
        mt += arrival[k] / n;
    }
    for (std::size_t k = 0; k < floor_x.size(); ++k) { sxx += (floor_x[k] - mx) * (floor_x[k] - mx); sxt += (floor_x[k] - mx) * (arrival[k] - mt); }
    const double speed = sxx / sxt;  // dx/dt of the front
    // The front stands `reach` short of a floor probe when it first reads melt; the melt's
    // last particles before the wall sit half a spacing from it.
    const double predicted = mt + (L - 0.5 * dp - (mx - reach)) / speed;
    std::printf("%s: front speed %.3f m/s (%.3f sqrt(2 g a)) from the floor probes; wall peak %.0f Pa at %.4f s after a rise of %.1f ms, "
                "predicted impact %.4f s (%+.1f %%)\n", scheme.c_str(), speed, speed / std::sqrt(2 * 9.81 * a), peak, peak_time,
                1e3 * (peak_time - rise_from), predicted, 100 * (peak_time / predicted - 1));
    EXPECT_NEAR(peak_time / predicted, 1.0, 0.05);
    EXPECT_GT(peak, 1000 * 9.81 * 0.1 * a);  // the impact, not the hydrostatic head of a thin film
}

TEST(PressureProbes, DamBreakImpactPeaksWhenTheFrontReachesTheFarWall) {
    expect_impact_when_the_front_arrives("paper");
    expect_impact_when_the_front_arrives("modern");
}

}  // namespace
