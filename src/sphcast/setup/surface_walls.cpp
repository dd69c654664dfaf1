#include "sphcast/setup/surface_walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "sphcast/core/error.hpp"
#include "sphcast/exec/parallel_for.hpp"
#include "sphcast/geometry/edge_table.hpp"

namespace sphcast {
namespace {

// Candidate points before thinning; `outward` is the direction away from the fluid.
struct Candidates {
    WallPoints p;
    void add(const Vec3d& x, const Vec3d& outward, double depth, int layer) {
        p.position.push_back(x);
        p.normal.push_back(-outward);
        p.depth.push_back(depth);
        p.layer.push_back(layer);
    }
};

// Unit vector a fraction s of the way along the great circle from unit a to unit b.
Vec3d slerp(const Vec3d& a, const Vec3d& b, double s) {
    const double angle = std::acos(std::clamp(dot(a, b), -1.0, 1.0));
    if (angle < 1e-9) return a;
    return unit_or_zero(a * std::sin((1 - s) * angle) + b * std::sin(s * angle));
}

int segments(double length, double dp) { return std::max(1, int(std::ceil(length / dp - 1e-9))); }

struct MeshEdge {
    std::uint32_t a, b;      // vertices
    std::uint32_t t0, t1;    // adjacent triangles
    bool convex;             // the cavity is convex there: offsets of the two faces diverge
};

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

// Layer 0: vertices, then points along edges, then inside faces, with at most dp between neighbours.
void surface_layer(const SurfaceMesh& m, const std::vector<MeshEdge>& edges, double dp, Candidates& c) {
    const auto vn = m.vertex_normals();
    for (std::uint32_t v = 0; v < m.vertices.size(); ++v) c.add(m.vertices[v], vn[v], 0, 0);
    for (const MeshEdge& e : edges) {
        const Vec3d a = m.vertices[e.a], b = m.vertices[e.b];
        const Vec3d n = unit_or_zero(m.face_normal(e.t0) + m.face_normal(e.t1));
        const int s = segments(norm(b - a), dp);
        for (int i = 1; i < s; ++i) c.add(a + (b - a) * (double(i) / s), n, 0, 0);
    }
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        const Vec3d a = m.corner(t, 0), ab = m.corner(t, 1) - a, ac = m.corner(t, 2) - a;
        const int n = segments(std::max({norm(ab), norm(ac), norm(ac - ab)}), dp);
        for (int i = 1; i < n; ++i)
            for (int j = 1; i + j < n; ++j) c.add(a + ab * (double(i) / n) + ac * (double(j) / n), m.face_normal(t), 0, 0);
    }
}

// Layer k: every face's lattice moved out along its normal, arcs around convex edges and
// spherical patches around their end vertices, so that the offset surface has no holes.
void offset_layer(const SurfaceMesh& m, const std::vector<MeshEdge>& edges, const std::vector<Vec3d>& vn,
                  double dp, int k, Candidates& c) {
    const double d = k * dp;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        const Vec3d nf = m.face_normal(t), a = m.corner(t, 0) + nf * d;
        const Vec3d ab = m.corner(t, 1) - m.corner(t, 0), ac = m.corner(t, 2) - m.corner(t, 0);
        const int n = segments(std::max({norm(ab), norm(ac), norm(ac - ab)}), dp);
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) c.add(a + ab * (double(i) / n) + ac * (double(j) / n), nf, d, k);
    }
    for (const MeshEdge& e : edges) {
        if (!e.convex) continue;
        const Vec3d n0 = m.face_normal(e.t0), n1 = m.face_normal(e.t1);
        const double angle = std::acos(std::clamp(dot(n0, n1), -1.0, 1.0));
        const int arc = segments(d * angle, dp);
        if (arc < 2) continue;
        const Vec3d a = m.vertices[e.a], b = m.vertices[e.b];
        const int s = segments(norm(b - a), dp);
        for (int i = 0; i <= s; ++i)
            for (int j = 1; j < arc; ++j) {
                const Vec3d dir = slerp(n0, n1, double(j) / arc);
                c.add(a + (b - a) * (double(i) / s) + dir * d, dir, d, k);
            }
        // Spherical triangles (vertex normal, n0, n1) at both ends close the corners.
        for (std::uint32_t v : {e.a, e.b}) {
            const double spread = std::max({angle, std::acos(std::clamp(dot(vn[v], n0), -1.0, 1.0)),
                                            std::acos(std::clamp(dot(vn[v], n1), -1.0, 1.0))});
            const int q = segments(d * spread, dp);
            for (int i = 0; i <= q; ++i)
                for (int j = 0; i + j <= q; ++j) {
                    const Vec3d dir = unit_or_zero(vn[v] * double(q - i - j) + n0 * double(i) + n1 * double(j));
                    c.add(m.vertices[v] + dir * d, dir, d, k);
                }
        }
    }
}

// Drops offset points that ended up in the cavity or nearer to another part of the
// surface than their layer (across a thin wall, inside a concave edge).
WallPoints keep_outside(const SurfaceMesh& m, const WallPoints& in, double dp) {
    std::vector<char> keep(in.size(), 1);
    for_each_particle_balanced(in.size(), [&](std::size_t i) {
        if (in.layer[i] == 0) return;
        keep[i] = !m.inside(in.position[i]) && m.nearest(in.position[i]).distance > in.depth[i] - 0.4 * dp;
    });
    WallPoints out;
    for (std::size_t i = 0; i < in.size(); ++i)
        if (keep[i]) {
            out.position.push_back(in.position[i]); out.normal.push_back(in.normal[i]);
            out.depth.push_back(in.depth[i]); out.layer.push_back(in.layer[i]);
        }
    return out;
}

// Keeps each point, in order, unless an already kept one lies within `radius`.
WallPoints thin(const WallPoints& in, double radius) {
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
    auto cell = [&](const Vec3d& x, int a) { return std::int64_t(std::floor(x[a] / radius)); };
    auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
        return std::uint64_t(i & 0x1FFFFF) << 42 | std::uint64_t(j & 0x1FFFFF) << 21 | std::uint64_t(k & 0x1FFFFF);
    };
    WallPoints out;
    for (std::size_t n = 0; n < in.size(); ++n) {
        const Vec3d& x = in.position[n];
        const std::int64_t ci = cell(x, 0), cj = cell(x, 1), ck = cell(x, 2);
        bool crowded = false;
        for (int i = -1; i <= 1 && !crowded; ++i)
            for (int j = -1; j <= 1 && !crowded; ++j)
                for (int k = -1; k <= 1 && !crowded; ++k) {
                    auto it = grid.find(key(ci + i, cj + j, ck + k));
                    if (it == grid.end()) continue;
                    for (std::uint32_t m : it->second)
                        if (norm2(out.position[m] - x) < radius * radius) { crowded = true; break; }
                }
        if (crowded) continue;
        grid[key(ci, cj, ck)].push_back(std::uint32_t(out.size()));
        out.position.push_back(x); out.normal.push_back(in.normal[n]);
        out.depth.push_back(in.depth[n]); out.layer.push_back(in.layer[n]);
    }
    return out;
}

// Removes the walls in front of the inlet: the patch face up to dp/10 short of its rim (the
// rim's own points stay and join the die's walls to the duct's), and every layer behind the
// patch up to dp/4 beyond the rim, so that rounding cannot leave walls across the duct mouth.
WallPoints cut_opening(const WallPoints& in, const InletPatch3D& inlet, double dp) {
    const PatchFrame f = patch_frame(inlet);
    WallPoints out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec3d r = in.position[i] - inlet.centre;
        const double along = dot(r, f.n), s = dot(r, f.e1), t = dot(r, f.e2);
        const bool on_patch = std::abs(along) <= 0.25 * dp && within_patch(inlet, s, t, 0.1 * dp);
        const bool behind = along < -0.25 * dp && within_patch(inlet, s, t, -0.25 * dp);
        if (on_patch || behind) continue;
        out.position.push_back(in.position[i]); out.normal.push_back(in.normal[i]);
        out.depth.push_back(in.depth[i]); out.layer.push_back(in.layer[i]);
    }
    return out;
}

// In-plane points (s, t) with in-plane outward normals around the rim moved out by `offset`.
struct RimPoint { double s, t, ns, nt; };

std::vector<RimPoint> rim_outline(const InletPatch3D& p, double offset, double dp) {
    std::vector<RimPoint> out;
    if (p.shape == InletPatch3D::Shape::circle) {
        const double r = p.radius + offset;
        const int n = segments(2 * std::numbers::pi * r, dp);
        for (int i = 0; i < n; ++i) {
            const double a = 2 * std::numbers::pi * i / n;
            out.push_back({r * std::cos(a), r * std::sin(a), std::cos(a), std::sin(a)});
        }
        return out;
    }
    const double hw = 0.5 * p.width, hh = 0.5 * p.height;
    // Four sides, each followed by a quarter circle of radius `offset` round the next corner.
    const double cs[4] = {hw, -hw, -hw, hw}, ct[4] = {hh, hh, -hh, -hh};
    for (int side = 0; side < 4; ++side) {
        const double a0 = side * std::numbers::pi / 2;
        const double ns = std::cos(a0), nt = std::sin(a0);
        const int from = (side + 3) % 4, to = side;  // corners bounding this side
        const double len = side % 2 == 0 ? p.height : p.width;
        const int n = segments(len, dp);
        for (int i = 0; i < n; ++i) {
            const double u = double(i) / n;
            out.push_back({cs[from] + (cs[to] - cs[from]) * u + ns * offset, ct[from] + (ct[to] - ct[from]) * u + nt * offset, ns, nt});
        }
        const int arc = segments(offset * std::numbers::pi / 2, dp);
        for (int j = 0; j < arc; ++j) {
            const double a = a0 + (std::numbers::pi / 2) * j / arc;
            out.push_back({cs[to] + std::cos(a) * offset, ct[to] + std::sin(a) * offset, std::cos(a), std::sin(a)});
        }
    }
    return out;
}

// Walls of the feeding duct: the rim outline at offsets k dp, from the patch plane back
// `length` along the inflow direction.
void duct_walls(const InletPatch3D& p, double length, double dp, int rows, Candidates& c) {
    const PatchFrame f = patch_frame(p);
    const int steps = segments(length, dp);
    for (int k = 0; k < rows; ++k)
        for (const RimPoint& r : rim_outline(p, k * dp, dp))
            for (int j = 0; j <= steps; ++j) {
                const Vec3d x = p.centre + f.e1 * r.s + f.e2 * r.t - f.n * (length * j / steps);
                c.add(x, f.e1 * r.ns + f.e2 * r.nt, k * dp, k);
            }
}

}  // namespace

WallPoints surface_wall_points(const SurfaceMesh& mesh, const SurfaceWallOptions& o) {
    if (!(o.spacing > 0)) throw InputError("surface walls: the particle spacing must be positive");
    if (o.rows < 1) throw InputError("surface walls: at least one wall layer is needed");
    const double dp = o.spacing;
    const auto edges = manifold_edges(mesh);
    const auto vn = mesh.vertex_normals();
    Candidates c;
    surface_layer(mesh, edges, dp, c);
    for (int k = 1; k < o.rows; ++k) offset_layer(mesh, edges, vn, dp, k, c);
    WallPoints walls = keep_outside(mesh, c.p, dp);
    if (o.inlet) {
        walls = cut_opening(walls, *o.inlet, dp);
        if (o.duct_length > 0) {
            Candidates duct;
            duct_walls(*o.inlet, o.duct_length, dp, o.rows, duct);
            for (std::size_t i = 0; i < duct.p.size(); ++i)
                if (!mesh.inside(duct.p.position[i])) {
                    walls.position.push_back(duct.p.position[i]); walls.normal.push_back(duct.p.normal[i]);
                    walls.depth.push_back(duct.p.depth[i]); walls.layer.push_back(duct.p.layer[i]);
                }
        }
    }
    return thin(walls, 0.5 * dp);
}

}  // namespace sphcast
