#pragma once
// Where the metal is in the mould cavity and when it got there, on a regular grid of
// cells about one particle spacing wide, sampled at output times:
//  - fill_fraction() over time is the filling curve;
//  - fill_time(cell) is the fill-time map (written for ParaView by output/vti.hpp);
//  - last_to_fill() is where the last metal arrives: where overflows and vents belong,
//    and where cold laps are likely if the metal arrives too cold;
//  - voids() lists the pockets of air and which of them are trapped (see voids.hpp).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "sphcast/analysis/grid_layout.hpp"
#include "sphcast/analysis/voids.hpp"
#include "sphcast/core/particles.hpp"

namespace sphcast {

template <int D>
class ParticleBins;

// fill_time of a cell that has never held metal; sorts after every real time.
inline constexpr double never_filled = std::numeric_limits<double>::infinity();

// A cell holds metal when the smoothed fluid fraction at its centre reaches this.
inline constexpr double metal_threshold = 0.5;

template <int D>
struct LastToFill {
    std::size_t cells = 0;
    double measure = 0;             // area in 2D, volume in 3D
    Vec<D, double> centroid{};      // mean of the cell centres
    double first_time = 0;          // earliest fill time among them (never_filled if none filled)
    double last_time = 0;           // latest fill time (never_filled if any never filled)
    std::size_t never_filled_cells = 0;
};

template <int D>
class OccupancyGrid {
public:
    using Point = Vec<D, double>;
    using Inside = std::function<bool(const Point&)>;

    // Cells of width cell_size cover [box_min, box_max] from box_min, the last cell on an
    // axis reaching past box_max when the box is not a whole number of cells. A cell is a
    // cavity cell when inside(its centre) holds; other cells are never counted.
    // Throws InputError unless cell_size > 0, box_max > box_min on every axis and at least
    // one cell centre is inside.
    OccupancyGrid(const Point& box_min, const Point& box_max, double cell_size, const Inside& inside);

    // Marks each cavity cell as metal or empty at `time`. The fluid fraction at a cell centre
    // x_c is f = sum_j V_j W(x_c - x_j, h) (cubic spline, Eq. 4) with V_j = m_j / rho_j;
    // the cell holds metal when f >= metal_threshold * f_full(x_c), where f_full is the same
    // sum over a completely filled cavity (the cavity cells, each of volume cell_size^D).
    // Dividing by f_full keeps cells in a wall's corner from reading as empty: there the
    // kernel reaches into the wall and even full metal gives f well below 1 (about 0.4 in a
    // 3D corner with h = 1.3 dp). Each cell gathers its own sum in a fixed particle order, so
    // the result does not depend on the thread count. A cell's fill time is the first sample
    // time at which it held metal; it stays even if the metal later leaves the cell.
    // Throws InputError unless h > 0 and volumes has one entry per position.
    void sample(double time, const std::vector<Vec<D>>& positions, const std::vector<real>& volumes, double h);

    // The same for the particles that carry metal (fluid and inlet_virtual), V = m / density.
    void sample(double time, const Particles<D>& p, double h);
    // The same for particles already binned on this grid's layout with support 2 h.
    void sample(double time, const ParticleBins<D>& bins, double h);
    // The same in two halves: at each cavity cell, in cavity_list() order, the bins'
    // 1 + values() fixed-point sums (ParticleBins::fixed_sums: f, then those of the values the
    // bins carry, which the thermal map reads), then the sample from f, which may add the parts
    // of several processes.
    std::vector<std::int64_t> cell_sums(const ParticleBins<D>& bins, double h) const;
    void sample(double time, std::span<const std::int64_t> cell_sums, double h);

    const GridLayout<D>& layout() const { return layout_; }
    std::size_t cell_count() const { return layout_.cell_count(); }
    Point centre(std::size_t cell) const { return layout_.centre(layout_.coords(cell)); }
    bool cavity(std::size_t cell) const { return cavity_[cell] != 0; }
    bool metal(std::size_t cell) const { return metal_[cell] != 0; }
    double fill_time(std::size_t cell) const { return fill_time_[cell]; }  // never_filled if never
    const std::vector<std::uint8_t>& cavity_flags() const { return cavity_; }
    const std::vector<std::uint8_t>& metal_flags() const { return metal_; }
    const std::vector<double>& fill_times() const { return fill_time_; }

    // Puts back the metal flags and fill times of an earlier sample (a resumed run).
    // Throws InputError unless both have one entry per cell.
    void restore(std::vector<std::uint8_t> metal, std::vector<double> fill_times);

    std::size_t cavity_cells() const { return cavity_list_.size(); }
    const std::vector<std::size_t>& cavity_list() const { return cavity_list_; }  // ascending
    std::size_t metal_cells() const { return metal_count_; }
    // Metal cavity cells / cavity cells at the latest sample (0 before any sample).
    double fill_fraction() const { return double(metal_count_) / cavity_list_.size(); }
    // The metal's share of the cavity's volume at the latest sample: the mean over cavity cells
    // of f / f_full, at most 1 each. A cell at least half full counts whole in fill_fraction(),
    // so melt broken up finer than a cell (spray, entrained air) shows as fill_fraction() running
    // ahead of this.
    double metal_volume_fraction() const { return metal_volume_; }
    // Area (2D) or volume (3D) of the cavity cells.
    double cavity_measure() const { return cavity_list_.size() * layout_.cell_measure(); }

    // The cells that filled last: at least `fraction` of the cavity cells, taken by fill time
    // from the latest down, never-filled cells first; every cell tied with the cut-off time
    // is included too, so the choice does not depend on cell order (with samples far apart a
    // whole sample's worth of cells may tie). Throws InputError unless 0 < fraction <= 1.
    LastToFill<D> last_to_fill(double fraction = 0.02) const;

    // Pockets of empty cavity cells at the latest sample; see find_voids in voids.hpp.
    std::vector<Void<D>> voids(const std::vector<Point>& vents = {}, std::size_t min_cells = 1) const {
        return find_voids(layout_, cavity_, metal_, vents, min_cells);
    }

private:
    void update_full_fraction(double h);

    GridLayout<D> layout_;
    std::vector<std::uint8_t> cavity_;
    std::vector<std::uint8_t> metal_;
    std::vector<double> fill_time_;
    std::vector<std::size_t> cavity_list_;  // cavity cell indices, ascending
    std::size_t metal_count_ = 0;
    double metal_volume_ = 0;
    // f_full per cavity cell (same order as cavity_list_), computed for full_h_.
    std::vector<double> full_fraction_;
    double full_h_ = 0;
};

// The cavity cells a gate at point `gate` feeds, ascending, with their distances from it:
// those within two cells of the nearest cavity cell's distance (a gate on the die's surface
// may lie off every cell's centre). The fronts' paths start there (FlowPath), and the gate
// freezes when their metal does (ThermalMap).
template <int D>
std::vector<std::pair<std::size_t, double>> gate_cells(const OccupancyGrid<D>& grid, const Vec<D, double>& gate);

}  // namespace sphcast
