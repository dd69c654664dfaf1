#pragma once
// Index arithmetic of a regular grid of cubic cells: cell (i, j, k) spans
// origin + [i, i+1) * size along x and likewise on the other axes; flat indices run
// x fastest, then y, then z, which is also VTK's ImageData cell order.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sphcast/core/vec.hpp"

namespace sphcast {

template <int D>
struct GridLayout {
    using Point = Vec<D, double>;
    using Index = std::array<int, D>;

    Point origin{};
    double size = 1;
    Index counts{};

    std::size_t cell_count() const {
        std::size_t n = 1;
        for (int a = 0; a < D; ++a) n *= static_cast<std::size_t>(counts[a]);
        return n;
    }

    // Area (2D) or volume (3D) of one cell.
    double cell_measure() const { return std::pow(size, D); }

    bool contains(const Index& c) const {
        for (int a = 0; a < D; ++a)
            if (c[a] < 0 || c[a] >= counts[a]) return false;
        return true;
    }

    std::size_t flat(const Index& c) const {
        std::size_t f = 0;
        for (int a = D - 1; a >= 0; --a) f = f * static_cast<std::size_t>(counts[a]) + static_cast<std::size_t>(c[a]);
        return f;
    }

    Index coords(std::size_t f) const {
        Index c{};
        for (int a = 0; a < D; ++a) {
            c[a] = static_cast<int>(f % static_cast<std::size_t>(counts[a]));
            f /= static_cast<std::size_t>(counts[a]);
        }
        return c;
    }

    // The cell a point falls in; may lie outside the grid (check with contains). Far-away
    // (and NaN) points are clamped to one cell beyond the grid so the int conversion cannot overflow.
    Index cell_of(const Point& x) const {
        Index c{};
        for (int a = 0; a < D; ++a) {
            const double k = std::floor((x[a] - origin[a]) / size);
            c[a] = !(k >= 0) ? -1 : k >= counts[a] ? counts[a] : static_cast<int>(k);
        }
        return c;
    }

    Point centre(const Index& c) const {
        Point x;
        for (int a = 0; a < D; ++a) x[a] = origin[a] + (c[a] + 0.5) * size;
        return x;
    }
};

// Calls f(flat index) for each cell sharing a face with cell `flat` (4 in 2D, 6 in 3D; fewer
// at the grid's edge), in a fixed order: -x, +x, -y, +y, -z, +z.
template <int D, class F>
void for_each_face_neighbour(const GridLayout<D>& g, std::size_t flat, F&& f) {
    const typename GridLayout<D>::Index x = g.coords(flat);
    for (int a = 0; a < D; ++a)
        for (int step : {-1, 1}) {
            auto y = x;
            y[a] += step;
            if (g.contains(y)) f(g.flat(y));
        }
}

// The components of the cells where flag is set, joined through faces: each cell's label, in
// the order of each component's first cell (-1 where flag is not set), and each one's size.
template <int D, class Flag>
std::vector<std::int32_t> face_components(const GridLayout<D>& g, const std::vector<Flag>& flag, std::vector<std::size_t>& sizes) {
    std::vector<std::int32_t> label(flag.size(), -1);
    std::vector<std::size_t> stack;
    sizes.clear();
    for (std::size_t seed = 0; seed < flag.size(); ++seed) {
        if (!flag[seed] || label[seed] >= 0) continue;
        const auto id = std::int32_t(sizes.size());
        sizes.push_back(0);
        label[seed] = id;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const std::size_t c = stack.back();
            stack.pop_back();
            ++sizes.back();
            for_each_face_neighbour(g, c, [&](std::size_t n) {
                if (flag[n] && label[n] < 0) { label[n] = id; stack.push_back(n); }
            });
        }
    }
    return label;
}

}  // namespace sphcast
