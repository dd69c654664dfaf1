// Dam-break benchmarks: particle-steps per second (all particles and fluid only), seconds per
// step, wall seconds per simulated second and bytes per particle for the 2D and 3D cases in
// cases/, at several resolutions, on 1 and 2 threads, at the default smoothing length and at
// h = 1.73 dp (about 170 neighbours in 3D).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

#ifndef SPHCAST_SOURCE_DIR
#define SPHCAST_SOURCE_DIR "."
#endif

namespace {

using namespace sphcast;

template <int D>
void dam_break(benchmark::State& state, const std::string& file, double spacing, double h_ratio, int threads) {
    const Case c = read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/" + file,
                             {"particles.spacing=" + std::to_string(spacing), "particles.smoothing_ratio=" + std::to_string(h_ratio)});
    omp_set_num_threads(threads);
    Setup<D> s = build_box_setup<D>(c);
    Simulation<D> sim(solver_config_of(c), std::move(s.particles), s.domain);
    sim.step(c.end_time);  // first step allocates the grids
    const double t0 = sim.time();
    const auto wall0 = std::chrono::steady_clock::now();
    for (auto _ : state) sim.step(c.end_time);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double n = double(sim.particles().size()), fluid = double(sim.particles().fluid.size());
    state.counters["particles"] = n;
    state.counters["particle_steps_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["fluid_particles"] = fluid;
    state.counters["fluid_particle_steps_per_s"] = benchmark::Counter(fluid, benchmark::Counter::kIsIterationInvariantRate);
    // Wall time of a step over its time step: how long a simulated second takes.
    state.counters["seconds_per_simulated_second"] = wall / (sim.time() - t0);
    state.counters["bytes_per_particle"] = double(sim.bytes()) / n;
    state.counters["threads"] = threads;
}

void register_all() {
    const double a = 0.05715;
    for (int threads : {1, 2}) {
        for (double ratio : {1.3, 1.73}) {
            for (int n : {20, 40, 80}) {
                const std::string name = "dam_break_2d/a_over_dp=" + std::to_string(n) + "/h_over_dp=" +
                                         std::to_string(ratio).substr(0, 4) + "/threads=" + std::to_string(threads);
                benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { dam_break<2>(st, "dam_break_2d.yaml", a / n, ratio, threads); })
                    ->Unit(benchmark::kMillisecond)->Iterations(n >= 80 ? 20 : 50);
            }
            // 3D: the column is a x a x 2a; a/dp = 20, 40, 80 gives about 16 k, 128 k and 1 M fluid particles.
            for (int n : {20, 40, 80}) {
                const std::string name = "dam_break_3d/a_over_dp=" + std::to_string(n) + "/h_over_dp=" +
                                         std::to_string(ratio).substr(0, 4) + "/threads=" + std::to_string(threads);
                benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { dam_break<3>(st, "dam_break_3d.yaml", a / n, ratio, threads); })
                    ->Unit(benchmark::kMillisecond)->Iterations(n >= 80 ? 3 : (n >= 40 ? 5 : 10));
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
