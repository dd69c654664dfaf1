// Step benchmarks: particle-steps per second (all particles, and the melt alone), seconds per
// simulated second, the bytes the fields hold per particle and the peak memory per particle
// above the program before the set-up (the set-up's transients included), on 1 and 2 threads.
//   dam_break_2d, dam_break_3d: the cases in cases/ at several resolutions, at the default
//     smoothing length and at h = 1.73 dp (about 170 neighbours in 3D);
//   peer_case: DualSPHysics' own dam break (bench/peer/ds_dambreak_3d.yaml, 170 k particles),
//     with the paper's scheme and with numerics.scheme: modern (each at its own smoothing
//     length), and with heat transfer on (thermal=conducting: the die's walls conduct;
//     thermal=held: h_c to a die held at its temperature) against off, at h = 1.3 dp;
//   periodic_box: a fully periodic box of melt from 10 k to 10 M particles, all of them fluid,
//     so the cost per particle-step shows whether a step is O(N).
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/output/memory.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/memory_check.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

#ifndef SPHCAST_SOURCE_DIR
#define SPHCAST_SOURCE_DIR "."
#endif

namespace {

using namespace sphcast;

template <int D>
void run_steps(benchmark::State& state, const Case& c, int threads) {
    omp_set_num_threads(threads);
    const bool peak_resets = reset_peak_resident();
    const double before = double(resident_bytes());
    Setup<D> s = build_box_setup<D>(c);
    Simulation<D> sim(solver_config_of(c), std::move(s.particles), s.domain);
    sim.step(c.end_time);  // the first step allocates the grids
    const double t0 = sim.time();
    const auto wall0 = std::chrono::steady_clock::now();
    for (auto _ : state) sim.step(c.end_time);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double n = double(sim.particles().size()), fluid = double(sim.particles().fluid.size());
    const double steps = double(state.iterations());
    state.counters["particles"] = n;
    state.counters["fluid_particles"] = fluid;
    state.counters["particle_steps_per_s"] = n * steps / wall;
    state.counters["fluid_particle_steps_per_s"] = fluid * steps / wall;
    state.counters["ns_per_particle_step"] = 1e9 * wall / (n * steps);
    // Wall time of the steps over the time they simulated: how long a simulated second takes.
    state.counters["seconds_per_simulated_second"] = wall / (sim.time() - t0);
    state.counters["bytes_per_particle"] = double(sim.bytes()) / n;
    // What `sphcast check` estimates (fields, neighbour search, per-step scratch) against the peak.
    const auto& p = sim.particles();
    const ParticleEstimate estimate{double(p.fluid.size() + p.inlet.size()), double(p.wall.size()), bytes_per_particle(p)};
    state.counters["estimated_bytes_per_particle"] = estimate.bytes() / n;
    if (peak_resets) state.counters["peak_bytes_per_particle"] = (double(peak_resident_bytes()) - before) / n;
    state.counters["threads"] = threads;
}

Case case_file(const std::string& file, std::vector<std::string> overrides) {
    return read_case(std::string(SPHCAST_SOURCE_DIR) + "/" + file, overrides);
}

std::string ratio_text(double r) { return std::to_string(r).substr(0, 4); }

// A periodic cube of n^3 fluid particles at rest with a small shear, no gravity: every
// particle has a full support and the cost per particle-step is the solver's alone.
Case periodic_box(int n) {
    const double dp = 1.0 / n;
    const std::string yaml = "name: periodic_box\ndimension: 3\nparticles: {spacing: " + std::to_string(dp) +
                             "}\nfluid: {max_velocity: 1}\ngravity: [0, 0, 0]\ntime: {end: 1, output_interval: 1}\n"
                             "domain: {periodic: [x, y, z], min: [0, 0, 0], max: [1, 1, 1]}\n"
                             "geometry:\n  fluid_boxes: [{min: [0, 0, 0], max: [1, 1, 1], velocity: [0.1, 0, 0]}]\n";
    return read_case_text(yaml, "periodic_box.yaml");
}

void register_all() {
    const double a = 0.05715;
    for (int threads : {1, 2}) {
        for (double ratio : {1.3, 1.73}) {
            for (int n : {20, 40, 80}) {
                const std::string name = "dam_break_2d/a_over_dp=" + std::to_string(n) + "/h_over_dp=" + ratio_text(ratio) +
                                         "/threads=" + std::to_string(threads);
                benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                    run_steps<2>(st, case_file("cases/dam_break_2d.yaml", {"particles.spacing=" + std::to_string(a / n),
                                                                            "particles.smoothing_ratio=" + std::to_string(ratio)}), threads);
                })->Unit(benchmark::kMillisecond)->Iterations(n >= 80 ? 20 : 50);
            }
            // 3D: the column is a x a x 2a; a/dp = 20, 40, 80 gives about 16 k, 128 k and 1 M fluid particles.
            for (int n : {20, 40, 80}) {
                const std::string name = "dam_break_3d/a_over_dp=" + std::to_string(n) + "/h_over_dp=" + ratio_text(ratio) +
                                         "/threads=" + std::to_string(threads);
                benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                    run_steps<3>(st, case_file("cases/dam_break_3d.yaml", {"particles.spacing=" + std::to_string(a / n),
                                                                            "particles.smoothing_ratio=" + std::to_string(ratio)}), threads);
                })->Unit(benchmark::kMillisecond)->Iterations(n >= 80 ? 3 : (n >= 40 ? 5 : 10));
            }
        }
        // The paper's scheme and the modern preset (numerics.scheme), each at its own smoothing
        // length (1.3 dp; Wendland C2 at 1.73 dp in 3D), the modern preset without particle shifting, its
        // terms without shifting on the paper's cubic spline at 1.3 dp, and the modern preset
        // with Morris' viscous term in place of the strain-rate passes: one step's cost each.
        for (const std::string scheme : {"paper", "modern", "modern_unshifted", "modern_unshifted_cubic", "modern_morris"}) {
            const std::string peer = "peer_case/scheme=" + scheme + "/threads=" + std::to_string(threads);
            std::vector<std::string> sets{"numerics.scheme=" + scheme.substr(0, scheme.find('_'))};
            if (scheme.find("unshifted") != std::string::npos) sets.push_back("numerics.shifting.enabled=false");
            if (scheme == "modern_morris") sets.push_back("numerics.viscous_form=morris");
            if (scheme == "modern_unshifted_cubic") sets.insert(sets.end(), {"numerics.kernel=cubic_spline", "particles.smoothing_ratio=1.3"});
            benchmark::RegisterBenchmark(peer.c_str(), [=](benchmark::State& st) {
                run_steps<3>(st, case_file("bench/peer/ds_dambreak_3d.yaml", sets), threads);
            })->Unit(benchmark::kMillisecond)->Iterations(10);
        }
        // The cost of heat transfer: the same case and scheme without it, with a conducting die
        // and with a die held behind an interface coefficient.
        for (const std::string thermal : {"off", "conducting", "held"}) {
            std::vector<std::string> sets{"numerics.scheme=paper"};
            if (thermal != "off") sets.push_back("thermal.enabled=true");
            if (thermal == "held") sets.push_back("thermal.die.heat_transfer_coefficient=1e4");
            const std::string name = "peer_case/scheme=paper/h_over_dp=1.30/thermal=" + thermal + "/threads=" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                run_steps<3>(st, case_file("bench/peer/ds_dambreak_3d.yaml", sets), threads);
            })->Unit(benchmark::kMillisecond)->Iterations(10);
        }
        // 22^3 = 10.6 k, 47^3 = 104 k, 100^3 = 1 M, 215^3 = 9.9 M particles.
        for (int n : {22, 47, 100, 215}) {
            const std::string name = "periodic_box/particles=" + std::to_string(n * n * n) + "/threads=" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { run_steps<3>(st, periodic_box(n), threads); })
                ->Unit(benchmark::kMillisecond)->Iterations(n >= 215 ? 2 : (n >= 100 ? 5 : 20));
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Large blocks always from mmap, so a benchmark's freed arrays leave the resident set and
    // the next one measures its own peak.
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
