#include "sphcast/analysis/neighbour_spacing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/neighbours/cell_grid.hpp"

namespace sphcast {

NeighbourSpacing NeighbourSpacingSums::figures() const {
    NeighbourSpacing s;
    if (counted == 0) return s;
    s.counted = std::size_t(counted);
    s.mean = nearest.value() / double(counted);
    s.min = min;
    s.paired_share = double(paired) / double(counted);
    return s;
}

template <int D>
NeighbourSpacingSums neighbour_spacing_sums(const ParticleGroup& fluid, double dp) {
    if (!(dp > 0)) throw InputError("neighbour_spacing: the particle spacing must be positive");
    const double reach = 2 * dp;  // a particle with no neighbour this close is not counted
    ParticleGroup pts = positions_of<D>(fluid, 0, fluid.size());
    CellGrid<D> grid;
    std::vector<std::uint32_t> order;  // the grid sorts the copy: copy k is particle order[k]
    grid.build(pts, real(reach), Domain<D>{}, nullptr, &order);
    const VectorRef<D> x = vector_field<D>(pts, "position");
    const std::uint8_t* ghost = halo_markers(fluid);

    NeighbourSpacingSums s;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (ghost && ghost[order.empty() ? i : order[i]]) continue;
        double best2 = reach * reach;
        grid.for_each_neighbour(x, x[i], [&](std::size_t j, const Vec<D>&, real r2) {
            if (j != i) best2 = std::min(best2, double(r2));
        });
        if (!(best2 < reach * reach)) continue;
        const double r = std::sqrt(best2) / dp;
        s.nearest.add(r);
        s.min = std::min(s.min, r);
        ++s.counted;
        s.paired += r < 0.5;
    }
    return s;
}

template NeighbourSpacingSums neighbour_spacing_sums<2>(const ParticleGroup&, double);
template NeighbourSpacingSums neighbour_spacing_sums<3>(const ParticleGroup&, double);

}  // namespace sphcast
