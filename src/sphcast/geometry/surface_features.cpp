#include "sphcast/geometry/surface_features.hpp"

#include <cmath>
#include <numbers>

#include "sphcast/geometry/edge_table.hpp"

namespace sphcast {
namespace {

double cos_degrees(double a) { return std::cos(a * std::numbers::pi / 180); }

std::vector<MeshEdge> manifold_edges(const SurfaceMesh& m) {
    std::vector<MeshEdge> out;
    const auto uses = sorted_edge_uses(m.triangles);
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
        if (j - i != 2) return;
        const EdgeUse &x = uses[i], &y = uses[i + 1];
        MeshEdge e{std::uint32_t(x.key >> 32), std::uint32_t(x.key), x.triangle, y.triangle, false};
        const Vec3d n0 = m.face_normal(e.t0);
        const std::uint32_t opposite = m.triangles[e.t1][(y.side + 2) % 3];
        e.convex = dot(n0, m.vertices[opposite] - m.vertices[e.a]) < 0;
        out.push_back(e);
    });
    return out;
}

// Grows a patch from each triangle not yet in one, across edges, taking the triangles whose
// normal is within the flat angle of the first one's: a plane split into many triangles is
// one patch, and a curved surface never chains into one.
std::vector<FlatPatch> flat_patches(const SurfaceMesh& m, const std::vector<MeshEdge>& edges, double flat_cos) {
    std::vector<std::vector<std::uint32_t>> across(m.triangles.size());
    for (const MeshEdge& e : edges) {
        across[e.t0].push_back(e.t1);
        across[e.t1].push_back(e.t0);
    }
    std::vector<char> taken(m.triangles.size(), 0);
    std::vector<FlatPatch> out;
    for (std::uint32_t seed = 0; seed < m.triangles.size(); ++seed) {
        if (taken[seed]) continue;
        taken[seed] = 1;
        FlatPatch p{{seed}, m.face_normal(seed)};
        for (std::size_t k = 0; k < p.triangles.size(); ++k)
            for (std::uint32_t t : across[p.triangles[k]])
                if (!taken[t] && dot(m.face_normal(t), p.normal) >= flat_cos) {
                    taken[t] = 1;
                    p.triangles.push_back(t);
                }
        out.push_back(std::move(p));
    }
    return out;
}

// The sharp edges at each vertex.
std::vector<std::vector<std::uint32_t>> sharp_edges_at(const SurfaceMesh& m, const std::vector<MeshEdge>& edges,
                                                       double sharp_cos) {
    std::vector<std::vector<std::uint32_t>> at(m.vertices.size());
    for (std::uint32_t e = 0; e < edges.size(); ++e)
        if (dot(m.face_normal(edges[e].t0), m.face_normal(edges[e].t1)) < sharp_cos) {
            at[edges[e].a].push_back(e);
            at[edges[e].b].push_back(e);
        }
    return at;
}

std::uint32_t other_end(const MeshEdge& e, std::uint32_t v) { return e.a == v ? e.b : e.a; }

// A vertex ends curves where other than two sharp edges meet or where the two turn by more
// than the bend angle.
std::vector<char> corner_flags(const SurfaceMesh& m, const std::vector<MeshEdge>& edges,
                               const std::vector<std::vector<std::uint32_t>>& at, double bend_cos) {
    std::vector<char> corner(m.vertices.size(), 0);
    for (std::uint32_t v = 0; v < m.vertices.size(); ++v) {
        if (at[v].empty()) continue;
        if (at[v].size() != 2) { corner[v] = 1; continue; }
        const Vec3d x = m.vertices[v];
        const Vec3d d0 = unit_or_zero(m.vertices[other_end(edges[at[v][0]], v)] - x);
        const Vec3d d1 = unit_or_zero(m.vertices[other_end(edges[at[v][1]], v)] - x);
        corner[v] = dot(d0, d1) > -bend_cos;  // straight on is -1
    }
    return corner;
}

// Follows sharp edges from vertex v along edge e up to the next corner or back to v.
FeatureCurve follow(const std::vector<MeshEdge>& edges, const std::vector<std::vector<std::uint32_t>>& at,
                    const std::vector<char>& corner, std::vector<char>& used, std::uint32_t v, std::uint32_t e) {
    FeatureCurve c;
    c.vertices.push_back(v);
    for (;;) {
        used[e] = 1;
        c.edges.push_back(e);
        v = other_end(edges[e], v);
        if (!corner[v] && v == c.vertices.front()) {
            c.closed = true;
            return c;
        }
        c.vertices.push_back(v);
        if (corner[v]) return c;
        e = at[v][0] == e ? at[v][1] : at[v][0];
    }
}

}  // namespace

SurfaceFeatures surface_features(const SurfaceMesh& mesh, const FeatureAngles& angles) {
    SurfaceFeatures f;
    f.edges = manifold_edges(mesh);
    f.patches = flat_patches(mesh, f.edges, cos_degrees(angles.flat));
    const auto at = sharp_edges_at(mesh, f.edges, cos_degrees(angles.sharp));
    const auto corner = corner_flags(mesh, f.edges, at, cos_degrees(angles.bend));
    std::vector<char> used(f.edges.size(), 0);
    for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        if (!corner[v]) continue;
        f.corners.push_back(v);
        for (std::uint32_t e : at[v])
            if (!used[e]) f.curves.push_back(follow(f.edges, at, corner, used, v, e));
    }
    // What is left are loops with no corner on them.
    for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v)
        for (std::uint32_t e : at[v])
            if (!used[e]) f.curves.push_back(follow(f.edges, at, corner, used, v, e));
    return f;
}

}  // namespace sphcast
