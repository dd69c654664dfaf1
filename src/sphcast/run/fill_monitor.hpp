#pragma once
// Watches the cavity during a run: samples the occupancy grid on its own clock (finer than
// the snapshots, so fill times are sharp), and at each snapshot records the trapped-air
// pockets. At the end: the fill-time map (VTI, and PNG in 2D), last-to-fill and void figures;
// with heat transfer also the thermal map (analysis/thermal_map.hpp): temperature at fill,
// cold shuts (cold_shuts.csv), misruns and the gate's freeze time. With a gate, the front's
// reach along the flow path (analysis/flow_path.hpp) at each sample.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "sphcast/analysis/flow_path.hpp"
#include "sphcast/analysis/occupancy.hpp"
#include "sphcast/analysis/thermal_map.hpp"
#include "sphcast/case/case.hpp"
#include "sphcast/core/archive.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/output/csv_io.hpp"
#include "sphcast/setup/case_setup.hpp"

namespace sphcast {

template <int D>
class FillMonitor {
public:
    // gate: a point of the gate (the inlet's centre), where the flow path starts and whose
    // freeze time the thermal map records.
    FillMonitor(const Case& c, const Cavity<D>& cavity, std::optional<Vec<D, double>> gate = std::nullopt);

    // Samples when the fill clock is due (or when forced, e.g. at a snapshot).
    void maybe_sample(double time, const Particles<D>& p, bool force = false);
    // Whether maybe_sample would sample at this time.
    bool due(double time) const { return time >= next_; }
    // A sample in two halves, so that a distributed run needs no gather: the fixed-point sums
    // of these particles alone at the cavity cells (OccupancyGrid::cell_sums: each cell's metal
    // fraction, and with heat transfer those of the thermal map's fields; the inlet set left
    // out on all processes but one), then the sample from those sums added over the processes
    // (exactly: they are integers). maybe_sample is the two on one process.
    std::vector<std::int64_t> part_sums(const Particles<D>& p, bool with_inlet) const;
    void sample_parts(double time, const std::vector<std::int64_t>& sums, bool force = false);
    double fill_fraction() const { return grid_.fill_fraction(); }
    double metal_volume_fraction() const { return grid_.metal_volume_fraction(); }
    // The front's flow distance from the gate at the latest sample (m; 0 without a gate).
    double front_distance() const { return front_; }
    bool has_gate() const { return flow_.has_value(); }
    // Records the voids of the latest sample under `time`.
    void record_voids(double time);
    // Writes voids.csv, fill.vti and fill_time.png into dir; with heat transfer also
    // cold_shuts.csv and temperature_at_fill.png.
    void write(const std::filesystem::path& dir, bool pictures, int picture_width) const;
    void add_figures(std::map<std::string, double>& figures) const;
    const OccupancyGrid<D>& grid() const { return grid_; }
    // The grid's flags and fill times, the sampling clock, the voids history and the fill time;
    // the clock alone without the outputs (the others processes' monitors only sum their parts).
    template <class A>
    void archive(A& a) {
        a(next_);
        a(last_sample_);
        a(time_full_);
        if (!a.outputs) return;
        std::vector<std::uint8_t> metal;
        std::vector<double> times;
        if constexpr (!A::loading) { metal = grid_.metal_flags(); times = grid_.fill_times(); }
        a(metal);
        a(times);
        if constexpr (A::loading) {
            try {
                grid_.restore(std::move(metal), std::move(times));
                if (flow_) front_ = flow_->reach(grid_);
            } catch (const InputError& e) {
                a.fail(e.what());
            }
        }
        archive_rows(a, voids_);
        if (thermal_) a(*thermal_);
    }

private:
    const Case& c_;
    const Cavity<D>& cavity_;
    OccupancyGrid<D> grid_;
    double interval_;
    double next_ = -1e300;
    double last_sample_ = 0;
    CsvTable voids_;
    double time_full_ = -1;  // when analysis.fill.stop_fraction (or 99 %) was first reached
    std::optional<ThermalMap<D>> thermal_;
    std::optional<FlowPath<D>> flow_;
    double front_ = 0;

    void sampled(double time);  // the front and the clocks after a sample
    void write_cell_picture(const std::filesystem::path& file, const std::vector<double>& values, const std::string& label,
                            const std::string& title, int picture_width) const;
};

}  // namespace sphcast
