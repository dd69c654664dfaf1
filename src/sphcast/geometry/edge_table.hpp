#pragma once
// Triangle edges sorted by their (smaller, larger) vertex pair, so that the uses of one
// edge are adjacent: the basis of the closed-surface check, orientation and adjacency.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

struct EdgeUse {
    std::uint64_t key;     // smaller vertex << 32 | larger vertex
    std::uint32_t triangle;
    std::uint8_t side;     // edge from corner `side` to corner side + 1
    bool forward;          // whether the triangle runs from the smaller vertex to the larger
};

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
}

inline std::vector<EdgeUse> sorted_edge_uses(const std::vector<Triangle>& triangles) {
    std::vector<EdgeUse> e;
    e.reserve(3 * triangles.size());
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        for (std::uint8_t k = 0; k < 3; ++k) {
            const std::uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
            e.push_back({edge_key(a, b), t, k, a < b});
        }
    std::sort(e.begin(), e.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
    });
    return e;
}

// Calls f(first, last) for each run of uses of one edge in a sorted list.
template <typename F>
void for_each_edge(const std::vector<EdgeUse>& e, F&& f) {
    for (std::size_t i = 0; i < e.size();) {
        std::size_t j = i + 1;
        while (j < e.size() && e[j].key == e[i].key) ++j;
        f(i, j);
        i = j;
    }
}

}  // namespace sphcast
