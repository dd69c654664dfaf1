#include "sphcast/analysis/flow_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace sphcast {
namespace {

// The offsets to the 3^D - 1 neighbours with their lengths in cells.
template <int D>
std::vector<std::pair<typename GridLayout<D>::Index, double>> neighbour_steps() {
    std::vector<std::pair<typename GridLayout<D>::Index, double>> steps;
    int n = 1;
    for (int a = 0; a < D; ++a) n *= 3;
    for (int k = 0; k < n; ++k) {
        typename GridLayout<D>::Index o{};
        int squares = 0;
        for (int a = 0, r = k; a < D; ++a, r /= 3) {
            o[a] = r % 3 - 1;
            squares += o[a] * o[a];
        }
        if (squares > 0) steps.push_back({o, std::sqrt(double(squares))});
    }
    return steps;
}

// Whether every cell of the box spanned by cell c and c + o is cavity (o's components in -1..1).
template <int D>
bool step_stays_in_cavity(const OccupancyGrid<D>& grid, const typename GridLayout<D>::Index& c,
                          const typename GridLayout<D>::Index& o) {
    int n = 1;
    for (int a = 0; a < D; ++a) n *= 2;
    for (int k = 0; k < n; ++k) {
        auto y = c;
        for (int a = 0; a < D; ++a)
            if (k >> a & 1) y[a] += o[a];
        if (!grid.layout().contains(y) || !grid.cavity(grid.layout().flat(y))) return false;
    }
    return true;
}

}  // namespace

template <int D>
FlowPath<D>::FlowPath(const OccupancyGrid<D>& grid, const Vec<D, double>& gate) : distance_(grid.cell_count(), unreached) {
    const GridLayout<D>& g = grid.layout();
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (const auto& [c, d] : gate_cells(grid, gate)) {
        gate_cells_.push_back(c);
        distance_[c] = d;
        open.push({d, c});
    }
    const auto steps = neighbour_steps<D>();
    while (!open.empty()) {
        const auto [d, c] = open.top();
        open.pop();
        if (d > distance_[c]) continue;
        length_ = std::max(length_, d);
        const auto x = g.coords(c);
        for (const auto& [o, cells] : steps) {
            if (!step_stays_in_cavity(grid, x, o)) continue;
            auto y = x;
            for (int a = 0; a < D; ++a) y[a] += o[a];
            const std::size_t f = g.flat(y);
            const double via = d + cells * g.size;
            if (via < distance_[f]) {
                distance_[f] = via;
                open.push({via, f});
            }
        }
    }
}

template <int D>
double FlowPath<D>::reach(const OccupancyGrid<D>& grid) const {
    std::vector<std::size_t> sizes;
    const std::vector<std::int32_t> body = face_components(grid.layout(), grid.metal_flags(), sizes);
    std::vector<char> joined(sizes.size(), 0);  // the components that hold a gate cell
    for (std::size_t c : gate_cells_)
        if (body[c] >= 0) joined[std::size_t(body[c])] = 1;
    double reach = 0;
    for (std::size_t c = 0; c < body.size(); ++c)
        if (body[c] >= 0 && joined[std::size_t(body[c])]) reach = std::max(reach, distance_[c]);
    return reach;
}

template class FlowPath<2>;
template class FlowPath<3>;

}  // namespace sphcast
