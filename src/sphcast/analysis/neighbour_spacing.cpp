#include "sphcast/analysis/neighbour_spacing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/core/vec.hpp"

namespace sphcast {

template <int D>
NeighbourSpacing neighbour_spacing(const ParticleGroup& fluid, double dp) {
    if (!(dp > 0)) throw InputError("neighbour_spacing: the particle spacing must be positive");
    using Cell = std::array<long long, D>;
    const double reach = 2 * dp;  // the bins' size: a neighbour within reach is in the 3^D bins around
    const std::size_t n = fluid.size();
    std::vector<Vec<D, double>> x(n);
    std::vector<std::pair<Cell, std::size_t>> bins(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec<D> xi = vector_at<D>(fluid, "position", i);
        for (int a = 0; a < D; ++a) {
            x[i][a] = xi[a];
            bins[i].first[a] = static_cast<long long>(std::floor(x[i][a] / reach));
        }
        bins[i].second = i;
    }
    std::sort(bins.begin(), bins.end());
    const auto by_cell = [](const std::pair<Cell, std::size_t>& b, const Cell& c) { return b.first < c; };

    std::vector<double> nearest;  // [dp], of the particles with a neighbour within reach
    nearest.reserve(n);
    for (const auto& [home, i] : bins) {
        double best2 = reach * reach;
        for (int k = 0; k < (D == 2 ? 9 : 27); ++k) {
            Cell c = home;
            for (int a = 0, rest = k; a < D; ++a, rest /= 3) c[a] += rest % 3 - 1;
            for (auto b = std::lower_bound(bins.begin(), bins.end(), c, by_cell); b != bins.end() && b->first == c; ++b) {
                if (b->second == i) continue;
                double r2 = 0;
                for (int a = 0; a < D; ++a) r2 += (x[b->second][a] - x[i][a]) * (x[b->second][a] - x[i][a]);
                best2 = std::min(best2, r2);
            }
        }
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
