#pragma once
// Pockets of air in a partly filled cavity: connected components of empty cavity cells.
//
// How a casting engineer reads them:
//  - metal_fraction is the share of a pocket's boundary faces that touch metal; the rest
//    touch the mould wall (or the edge of the grid).
//  - A pocket with metal on its boundary and no vent (trapped()) is air the metal is
//    closing in: it can only shrink by compressing, so expect gas porosity or a misrun
//    there unless a vent or overflow is placed in it. metal_fraction = 1 is a bubble
//    entirely inside the melt; a low value is a blind corner the front is sealing off.
//  - A vented pocket still drains through its vent and is not a defect by itself.
//  - Before metal arrives the whole cavity is one pocket with metal_fraction 0.
// Comparing the pockets over successive output times shows where air gets caught and
// whether it reaches a vent before the pocket closes.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sphcast/analysis/grid_layout.hpp"

namespace sphcast {

template <int D>
struct Void {
    int id = 0;                    // 0, 1, ... in order of the pocket's first cell (flat index)
    double measure = 0;            // area in 2D, volume in 3D
    Vec<D, double> centroid{};     // mean of its cell centres
    std::size_t cells = 0;
    Vec<D, double> box_min{}, box_max{};  // bounding box of its cells (outer cell faces)
    double metal_fraction = 0;     // boundary faces touching metal / all boundary faces
    bool vented = false;           // one of the vent points lies in one of its cells

    // Air the metal is closing in with no way out.
    bool trapped() const { return metal_fraction > 0 && !vented; }
};

// Components of cells with cavity[c] && !metal[c], joined through faces (4 neighbours in
// 2D, 6 in 3D). A vent is a point; it vents the pocket whose cell contains it, so place
// vents inside the cavity (half a cell in from the wall), not on the wall itself. Vents
// outside every pocket are ignored. Pockets of fewer than min_cells cells are left out;
// ids number the reported pockets only. One serial pass: the result is deterministic.
// Throws std::invalid_argument unless both flag arrays have layout.cell_count() entries.
template <int D>
std::vector<Void<D>> find_voids(const GridLayout<D>& layout, const std::vector<std::uint8_t>& cavity,
                                const std::vector<std::uint8_t>& metal,
                                const std::vector<Vec<D, double>>& vents = {}, std::size_t min_cells = 1);

}  // namespace sphcast
