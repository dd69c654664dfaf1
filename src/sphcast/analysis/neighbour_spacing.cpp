#include "sphcast/analysis/neighbour_spacing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/neighbours/cell_grid.hpp"

namespace sphcast {

template <int D>
NeighbourSpacing neighbour_spacing(const ParticleGroup& fluid, double dp) {
    if (!(dp > 0)) throw InputError("neighbour_spacing: the particle spacing must be positive");
    const double reach = 2 * dp;  // a particle with no neighbour this close is not counted
    ParticleGroup pts = positions_of<D>(fluid, 0, fluid.size());
    CellGrid<D> grid;
    grid.build(pts, real(reach), Domain<D>{});
    const VectorRef<D> x = vector_field<D>(pts, "position");

    std::vector<double> nearest;  // [dp], of the particles with a neighbour within reach
    nearest.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        double best2 = reach * reach;
        grid.for_each_neighbour(x, x[i], [&](std::size_t j, const Vec<D>&, real r2) {
            if (j != i) best2 = std::min(best2, double(r2));
        });
        if (best2 < reach * reach) nearest.push_back(std::sqrt(best2) / dp);
    }
    NeighbourSpacing s;
    if (nearest.empty()) return s;
    std::sort(nearest.begin(), nearest.end());  // sums in one order, whatever the particles' order
    double sum = 0;
    for (const double r : nearest) sum += r;
    s.counted = nearest.size();
    s.mean = sum / double(s.counted);
    s.min = nearest.front();
    s.paired_share = double(std::lower_bound(nearest.begin(), nearest.end(), 0.5) - nearest.begin()) / double(s.counted);
    return s;
}

template NeighbourSpacing neighbour_spacing<2>(const ParticleGroup&, double);
template NeighbourSpacing neighbour_spacing<3>(const ParticleGroup&, double);

}  // namespace sphcast
