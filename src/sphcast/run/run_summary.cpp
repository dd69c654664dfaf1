#include "sphcast/run/run_summary.hpp"

#include <algorithm>

#include <omp.h>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/analysis/neighbour_spacing.hpp"
#include "sphcast/output/json.hpp"
#include "sphcast/output/memory.hpp"

namespace sphcast {
namespace {

template <int D>
void add_inlet_figures(const Case& c, const Simulation<D>& sim, const AcrossProcesses<D>& across, Figures& f) {
    const double k = D == 2 ? c.geometry_file.thickness : 1.0;  // 2D masses are per unit thickness
    const Inlet<D>& in = *sim.inlet();
    const Particles<D>& p = sim.particles();
    Vec<D, double> g;
    for (int a = 0; a < D; ++a) g[a] = c.gravity[a];
    f["injected_mass"] = k * in.injected_mass();
    f["fluid_mass"] = k * across.sum(field_sums<D>(p.fluid, c.density, g).total_mass);
    f["outflow_mass"] = k * across.sum(sim.outflow_mass());
    f["injected_particles"] = double(in.particles_spawned());
    f["inlet_particles"] = double(p.inlet.size());  // every process holds the inlet set
    f["gate_velocity_end"] = in.profile().gate_velocity(sim.time());
    // Volume flow against velocity x gate area: injected volume over the swept gate volume.
    const double swept = in.profile().displacement(c.start_time, sim.time()) * in.shape().gate_measure;
    f["inlet_flow_ratio"] = swept > 0 ? (in.injected_volume() + in.travel() * in.shape().gate_measure) / swept : 0.0;
}

// The melt's nearest distances over the processes: each its own particles, their neighbours
// among its own and the ghost copies.
template <int D>
NeighbourSpacing neighbour_spacing_across(Simulation<D>& sim, double dp, const AcrossProcesses<D>& across) {
    NeighbourSpacingSums s = sim.with_ghosts([&](const Particles<D>& p) { return neighbour_spacing_sums<D>(p.fluid, dp); });
    if (!across.distributed()) return s.figures();
    NeighbourSpacingSums all;
    all.nearest.add(across.sum(s.nearest));
    all.min = across.min(s.min);
    all.counted = std::int64_t(across.sum(double(s.counted)));
    all.paired = std::int64_t(across.sum(double(s.paired)));
    return all.figures();
}

}  // namespace

template <int D>
Figures run_figures(const Case& c, Simulation<D>& sim, const RunTotals& totals, const RunClock& clock,
                    const std::optional<Cavity<D>>& cavity, const FillMonitor<D>* fill, ValidationProbe<D>* probe,
                    const AcrossProcesses<D>& across) {
    Figures f;
    const NeighbourSpacing spacing = neighbour_spacing_across(sim, c.spacing, across);
    const Particles<D>& p = sim.particles();  // this process's melt, no ghosts
    auto count = [&](std::size_t n) { return across.sum(double(n)); };
    f["steps"] = double(sim.steps());
    f["end_time"] = sim.time();
    f["wall_seconds"] = clock.wall_seconds;
    f["particles"] = totals.particles;
    f["fluid_particles"] = count(p.fluid.size());
    f["wall_particles"] = totals.wall_particles;
    f["particle_steps_per_second"] = clock.particle_steps / std::max(clock.wall_seconds, 1e-9);
    f["stepping_seconds"] = clock.stepping_seconds;
    f["stepping_particle_steps_per_second"] = clock.particle_steps / std::max(clock.stepping_seconds, 1e-9);
    f["bytes_per_particle"] = totals.bytes / std::max(1.0, totals.particles);
    // Process 0's peak (it makes the set-up and gathers the pictures), and over the processes
    // the largest and their sum.
    const double peak = double(peak_resident_bytes());
    f["peak_memory_bytes"] = peak;
    f["peak_memory_bytes_max"] = across.max(peak);
    f["peak_memory_bytes_total"] = across.sum(peak);
    f["max_density_deviation"] = sim.max_density_deviation();
    f["particles_outside_walls"] = count(particles_outside_walls(c, p));
    f["neighbour_spacing_mean"] = spacing.mean;
    f["neighbour_spacing_min"] = spacing.min;
    f["paired_share"] = spacing.paired_share;
    f["threads"] = omp_get_max_threads();
    if (sim.inlet()) add_inlet_figures(c, sim, across, f);
    if (fill) fill->add_figures(f);
    if (cavity) f["particles_outside_cavity"] = count(cavity->fluid_outside(p));
    if (probe) probe->finish(sim.time(), p, across, f);
    return f;
}

void write_summary(const std::filesystem::path& path, const Case& c, const Figures& figures) {
    JsonObject json;
    for (const auto& [k, v] : figures) json.set(k, v);
    JsonObject summary;
    summary.set("case", c.name).set("source", c.source_file).set("dimension", c.dimension)
           .set("version", std::string(SPHCAST_VERSION)).set("figures", json);
    summary.write(path);
}

template Figures run_figures<2>(const Case&, Simulation<2>&, const RunTotals&, const RunClock&, const std::optional<Cavity<2>>&,
                                const FillMonitor<2>*, ValidationProbe<2>*, const AcrossProcesses<2>&);
template Figures run_figures<3>(const Case&, Simulation<3>&, const RunTotals&, const RunClock&, const std::optional<Cavity<3>>&,
                                const FillMonitor<3>*, ValidationProbe<3>*, const AcrossProcesses<3>&);

}  // namespace sphcast
