#pragma once
// How far the metal has come from the gate along its way through the cavity, the figure a
// casting engineer reads off a short shot: each cavity cell's flow distance is the length of
// the shortest path from the gate through cavity cells (analysis/occupancy.hpp's grid); the
// front's reach at a sample is the largest flow distance among the metal cells joined to the
// gate through metal, so spray thrown ahead of the body does not count.
// Paths step to the 3^D - 1 neighbouring cells (a diagonal step only where every cell it
// passes is cavity, so no path cuts a wall's corner): in an oblique direction a path is up to
// 8 % longer than the straight line, the same at every cell size, so runs at different
// spacings compare.
#include <cstddef>
#include <limits>
#include <vector>

#include "sphcast/analysis/occupancy.hpp"

namespace sphcast {

template <int D>
class FlowPath {
public:
    static constexpr double unreached = std::numeric_limits<double>::infinity();

    // gate: a point of the gate. The cavity cells within two cells of the cavity cell nearest
    // to it start the paths, at their distance from it.
    FlowPath(const OccupancyGrid<D>& grid, const Vec<D, double>& gate);

    double distance(std::size_t cell) const { return distance_[cell]; }  // unreached off every path
    // The longest flow distance: the far end of the cavity.
    double length() const { return length_; }
    // The front's reach at the grid's latest sample; 0 while no gate cell holds metal.
    double reach(const OccupancyGrid<D>& grid) const;

private:
    std::vector<double> distance_;
    std::vector<std::size_t> gate_cells_;
    double length_ = 0;
};

}  // namespace sphcast
