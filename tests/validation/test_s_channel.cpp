// The paper's S-channel (cases/s_channel_2d.yaml) at a coarse 2 mm spacing: the jet from the
// 12 mm gate at 8.7 m/s keeps its speed along the lower channel, so its front reaches the
// lower curved region (x = 140 mm, 160 mm from the gate) after 160 mm / 8.7 m/s = 18.4 ms;
// no particle crosses a wall, and the mass balance is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sphcast/case/reader.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace {

using namespace sphcast;

TEST(SChannel, FrontReachesTheLowerCurveOnTimeAndNothingLeaks) {
    const Case c = read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/s_channel_2d.yaml",
                             {"particles.spacing=0.002", "time.end=0.03", "time.output_times=[]"});
    CaseSetup<2> s = build_case_setup<2>(c);
    ASSERT_TRUE(s.cavity && s.inlet);
    const Cavity<2> cavity = *s.cavity;
    Simulation<2> sim(solver_config_of(c), std::move(s.particles), s.domain, std::move(s.inlet));
    double arrival = -1;
    std::size_t leaked = 0;
    while (sim.time() < 0.025) {
        sim.step(0.025);
        const auto& p = sim.particles();
        leaked += cavity.fluid_outside(p);
        const VectorRef<2> x = vector_field<2>(p.fluid, "position");
        double front = -1;
        for (std::size_t i = 0; i < p.fluid.size(); ++i)
            if (double(x.c[1][i]) < 0.030) front = std::max(front, double(x.c[0][i]));  // the lower channel only
        if (arrival < 0 && front >= 0.140) arrival = sim.time();
    }
    const double expected = 0.160 / 8.7;
    std::printf("front at x = 140 mm after %.2f ms (expected %.2f ms)\n", 1e3 * arrival, 1e3 * expected);
    EXPECT_NEAR(arrival / expected, 1.0, 0.10);
    EXPECT_EQ(leaked, 0u);
    const ParticleGroup& fluid = sim.particles().fluid;
    const float* mass = fluid.scalar_data("mass");
    double inside = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) inside += mass[i];
    EXPECT_EQ(sim.inlet()->injected_mass(), inside);
    EXPECT_GT(sim.inlet()->particles_spawned(), 600u);  // 8.7 m/s / 2 mm x 6 across x 25 ms = 652
}

}  // namespace
