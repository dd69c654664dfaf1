#pragma once
// What a casting engineer reads of the metal's temperature on the occupancy grid
// (analysis/occupancy.hpp), sampled with it:
//  - temperature_at_fill(cell): the metal's temperature when the cell first filled; its lowest
//    value is the coldest front, and the share above liquidus how much filled fully liquid;
//  - cold shuts: where two separate fronts met, with both fronts' temperatures there (the
//    colder one decides the risk: below liquidus the fronts may not fuse);
//  - freeze_time(cell): when the metal there first reached the rigidity fraction;
//  - misruns: cavity never filled whose border is frozen metal (the path to it froze);
//  - the gate's freeze time: when the metal of the cells it feeds (gate_cells) became rigid.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sphcast/analysis/occupancy.hpp"
#include "sphcast/core/particles.hpp"

namespace sphcast {

template <int D>
struct FrontMeeting {
    double time = 0;
    Vec<D, double> centroid{};  // of the cells where the two fronts met
    std::size_t cells = 0;
    double front_a = 0, front_b = 0;  // the two fronts' temperatures next to the meeting
    double colder() const { return front_a < front_b ? front_a : front_b; }
};

template <int D>
struct Misrun {
    std::size_t cells = 0;
    double measure = 0;
    Vec<D, double> centroid{};
    double freeze_time = 0;  // the median freeze time of the frozen metal round it
};

struct ThermalMapOptions {
    double liquidus = 0;
    double rigid_fraction = 1;
    std::size_t min_front_cells = 1;  // fronts smaller than this (spray) are not counted as meeting
};

template <int D>
class ThermalMap {
public:
    static constexpr double none = std::numeric_limits<double>::quiet_NaN();

    // gate: a point of the gate, for its freeze time (none without an inlet).
    ThermalMap(const OccupancyGrid<D>& grid, const ThermalMapOptions& o, std::optional<Vec<D, double>> gate);

    // After grid.sample(time, ...): the metal cells' temperature and solid fraction from the
    // fluid and inlet particles (Shepard averages at the cell centres), new fills, freezes and
    // meetings of fronts. `before` is the metal flags of the grid's previous sample.
    void sample(double time, const std::vector<std::uint8_t>& before, const Particles<D>& p, double h);
    // The same from the grid's cell sums (OccupancyGrid::cell_sums) over metal particles
    // binned carrying the values of fields() in that order, sums_per_cell at each cavity
    // cell; they may add the parts of several processes.
    void sample(double time, const std::vector<std::uint8_t>& before, std::span<const std::int64_t> cell_sums);
    static std::vector<std::string> fields() { return {"temperature", "solid_fraction"}; }
    static constexpr std::size_t sums_per_cell = 3;  // the fluid fraction, then fields()

    const std::vector<double>& temperature_at_fill() const { return fill_temperature_; }  // NaN: not filled
    const std::vector<double>& freeze_times() const { return freeze_time_; }               // inf: never
    const std::vector<double>& cold_shut_temperatures() const { return cold_shut_; }      // NaN: no meeting
    const std::vector<FrontMeeting<D>>& meetings() const { return meetings_; }
    std::vector<Misrun<D>> misruns() const;
    double gate_freeze_time() const { return gate_freeze_; }  // inf: did not freeze

    // summary.json: lowest_fill_temperature, filled_above_liquidus, cold_shuts,
    // coldest_meeting_temperature (and where), misrun_measure, misrun_freeze_time (and where),
    // gate_freeze_time (-1 where there is none).
    void add_figures(std::map<std::string, double>& f) const;

    template <class A>
    void archive(A& a) {
        a(fill_temperature_);
        a(freeze_time_);
        a(cold_shut_);
        a(gate_freeze_);
        std::uint64_t n = meetings_.size();
        a(n);
        if constexpr (A::loading) meetings_.resize(std::size_t(n));
        for (FrontMeeting<D>& m : meetings_) {
            a(m.time);
            for (int k = 0; k < D; ++k) a(m.centroid[k]);
            std::uint64_t cells = m.cells;
            a(cells);
            m.cells = std::size_t(cells);
            a(m.front_a);
            a(m.front_b);
        }
        if constexpr (A::loading)
            if (fill_temperature_.size() != grid_.cell_count() || freeze_time_.size() != grid_.cell_count() ||
                cold_shut_.size() != grid_.cell_count())
                a.fail("the thermal map was saved for another occupancy grid");
    }

private:
    void find_meetings(double time, const std::vector<std::uint8_t>& before, const std::vector<double>& temperature);

    const OccupancyGrid<D>& grid_;
    ThermalMapOptions o_;
    std::vector<std::size_t> gate_cells_;
    std::vector<double> fill_temperature_, freeze_time_, cold_shut_;
    std::vector<FrontMeeting<D>> meetings_;
    double gate_freeze_ = std::numeric_limits<double>::infinity();
};

}  // namespace sphcast
