#include "sphcast/geometry/mesh_repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "sphcast/geometry/edge_table.hpp"

namespace sphcast {
namespace {

// Vertex order along x, then y, then z: identical points become neighbours in it.
std::vector<std::uint32_t> lexicographic_order(const std::vector<Vec3d>& v) {
    std::vector<std::uint32_t> order(v.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return v[a].c != v[b].c ? v[a].c < v[b].c : a < b;
    });
    return order;
}

// Representative of each vertex for tolerance 0: the first of each run of equal points.
std::vector<std::uint32_t> merge_identical(const std::vector<Vec3d>& v) {
    std::vector<std::uint32_t> rep(v.size());
    const auto order = lexicographic_order(v);
    for (std::size_t i = 0; i < order.size(); ++i)
        rep[order[i]] = (i > 0 && v[order[i]] == v[order[i - 1]]) ? rep[order[i - 1]] : order[i];
    return rep;
}

// Representative for a positive tolerance: the first earlier vertex (in index order)
// within reach, found on a hash grid of cell size `tolerance`.
std::vector<std::uint32_t> merge_within(const std::vector<Vec3d>& v, double tolerance) {
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
    auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
        return std::uint64_t(i & 0x1FFFFF) << 42 | std::uint64_t(j & 0x1FFFFF) << 21 | std::uint64_t(k & 0x1FFFFF);
    };
    std::vector<std::uint32_t> rep(v.size());
    for (std::uint32_t n = 0; n < v.size(); ++n) {
        std::array<std::int64_t, 3> c;
        // Clamped in double: a coordinate beyond tolerance * 2^63 would not convert (undefined
        // behaviour), and the key keeps 21 bits per axis anyway.
        for (int a = 0; a < 3; ++a) c[a] = std::int64_t(std::clamp(std::floor(v[n][a] / tolerance), -4e18, 4e18));
        rep[n] = n;
        for (int i = -1; i <= 1 && rep[n] == n; ++i)
            for (int j = -1; j <= 1 && rep[n] == n; ++j)
                for (int k = -1; k <= 1 && rep[n] == n; ++k) {
                    auto it = grid.find(key(c[0] + i, c[1] + j, c[2] + k));
                    if (it == grid.end()) continue;
                    for (std::uint32_t m : it->second)
                        if (norm(v[m] - v[n]) <= tolerance) { rep[n] = m; break; }
                }
        if (rep[n] == n) grid[key(c[0], c[1], c[2])].push_back(n);
    }
    return rep;
}

}  // namespace

void weld_vertices(SurfaceMesh& mesh, double tolerance) {
    const auto rep = tolerance > 0 ? merge_within(mesh.vertices, tolerance) : merge_identical(mesh.vertices);
    std::vector<std::uint32_t> index(mesh.vertices.size(), UINT32_MAX);
    std::vector<Vec3d> kept;
    for (std::uint32_t n = 0; n < mesh.vertices.size(); ++n)
        if (rep[n] == n) { index[n] = std::uint32_t(kept.size()); kept.push_back(mesh.vertices[n]); }
    std::vector<Triangle> tris;
    tris.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) {
        const Triangle r{index[rep[t[0]]], index[rep[t[1]]], index[rep[t[2]]]};
        if (r[0] != r[1] && r[1] != r[2] && r[2] != r[0]) tris.push_back(r);
    }
    mesh.vertices = std::move(kept);
    mesh.triangles = std::move(tris);
    mesh.reindex();
}

namespace {

// One refinement pass; returns whether any edge was split.
bool split_long_edges(SurfaceMesh& mesh, double max_edge) {
    std::unordered_map<std::uint64_t, std::uint32_t> midpoint;
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            const std::uint64_t key = edge_key(a, b);
            if (norm(mesh.vertices[a] - mesh.vertices[b]) <= max_edge || midpoint.count(key)) continue;
            midpoint[key] = std::uint32_t(mesh.vertices.size());
            mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]) * 0.5);
        }
    if (midpoint.empty()) return false;
    std::vector<Triangle> out;
    out.reserve(4 * mesh.triangles.size());
    for (Triangle t : mesh.triangles) {
        std::array<std::uint32_t, 3> m;
        int marked = 0;
        for (int k = 0; k < 3; ++k) {
            auto it = midpoint.find(edge_key(t[k], t[(k + 1) % 3]));
            m[k] = it == midpoint.end() ? UINT32_MAX : it->second;
            marked += it != midpoint.end();
        }
        // Rotate the corners so that the split edges come first: edge 0 for one, edges 0 and 1 for two.
        for (int turn = 0; turn < 3; ++turn) {
            const bool ready = marked == 1 ? m[0] != UINT32_MAX : marked == 2 ? m[2] == UINT32_MAX : true;
            if (ready) break;
            std::rotate(t.begin(), t.begin() + 1, t.end());
            std::rotate(m.begin(), m.begin() + 1, m.end());
        }
        if (marked == 0) out.push_back(t);
        else if (marked == 1) { out.push_back({t[0], m[0], t[2]}); out.push_back({m[0], t[1], t[2]}); }
        else if (marked == 2) {
            out.push_back({m[0], t[1], m[1]}); out.push_back({t[0], m[0], m[1]}); out.push_back({t[0], m[1], t[2]});
        } else {
            out.push_back({t[0], m[0], m[2]}); out.push_back({m[0], t[1], m[1]});
            out.push_back({m[2], m[1], t[2]}); out.push_back({m[0], m[1], m[2]});
        }
    }
    mesh.triangles = std::move(out);
    return true;
}

}  // namespace

void refine_edges(SurfaceMesh& mesh, double max_edge) {
    if (max_edge <= 0) return;
    while (split_long_edges(mesh, max_edge)) {}
    mesh.reindex();
}

}  // namespace sphcast
