#include "sphcast/setup/surface_walls.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <queue>
#include <unordered_map>

#include "sphcast/core/error.hpp"
#include "sphcast/exec/parallel_for.hpp"
#include "sphcast/geometry/surface_features.hpp"

namespace sphcast {
namespace {

// Spacing rules, in dp. Within a layer no two particles are closer than `same_layer`: just
// over half a lattice cell's diagonal, so that the gap fill leaves whole lattice cells alone.
// Layers are dp apart by construction; across them only near-coincident points, where offset
// surfaces fold, are dropped. The fill's candidates lie `fill_step` apart, so every point of a
// layer ends within about same_layer + fill_step / 2 of one of its particles.
constexpr double same_layer = 0.71;
constexpr double across_layers = 0.5;
constexpr double fill_step = 0.1;

// A wall point before it is kept; `outward` points away from the fluid.
struct Candidate {
    Vec3d x, outward;
    double depth;
    int layer;
};

// Unit vector a fraction s of the way along the great circle from unit a to unit b.
Vec3d slerp(const Vec3d& a, const Vec3d& b, double s) {
    const double angle = std::acos(std::clamp(dot(a, b), -1.0, 1.0));
    if (angle < 1e-9) return a;
    return unit_or_zero(a * std::sin((1 - s) * angle) + b * std::sin(s * angle));
}

double angle_between(const Vec3d& a, const Vec3d& b) { return std::acos(std::clamp(dot(a, b), -1.0, 1.0)); }

int segments(double length, double dp) { return std::max(1, int(std::ceil(length / dp - 1e-9))); }

// The points kept so far on a hash grid, and the spacing rule between them.
class SpacedPoints {
public:
    SpacedPoints(double same_layer, double across_layers)
        : same_(same_layer), across_(across_layers), cell_(std::max(same_layer, across_layers)) {}

    bool crowded(const Vec3d& x, int layer) const {
        bool near = false;
        for_each_within(x, 1, [&](std::uint32_t m, double r2) {
            const double limit = kept_.layer[m] == layer ? same_ : across_;
            near = near || r2 < limit * limit;
        });
        return near;
    }

    // The distance to the nearest kept point of the layer, up to twice the same-layer spacing.
    double clearance(const Vec3d& x, int layer) const {
        double r2 = 4 * same_ * same_;
        for_each_within(x, 2, [&](std::uint32_t m, double d2) {
            if (kept_.layer[m] == layer) r2 = std::min(r2, d2);
        });
        return std::sqrt(r2);
    }

    void add(const Candidate& c) {
        grid_[key(cell(c.x))].push_back(std::uint32_t(kept_.size()));
        kept_.position.push_back(c.x);
        kept_.normal.push_back(-c.outward);
        kept_.depth.push_back(c.depth);
        kept_.layer.push_back(c.layer);
    }

    void add_unless_crowded(const Candidate& c) {
        if (!crowded(c.x, c.layer)) add(c);
    }

    WallPoints take() { return std::move(kept_); }

private:
    using Cell = std::array<std::int64_t, 3>;
    Cell cell(const Vec3d& x) const {
        return {std::int64_t(std::floor(x[0] / cell_)), std::int64_t(std::floor(x[1] / cell_)), std::int64_t(std::floor(x[2] / cell_))};
    }
    static std::uint64_t key(const Cell& c) {
        return std::uint64_t(c[0] & 0x1FFFFF) << 42 | std::uint64_t(c[1] & 0x1FFFFF) << 21 | std::uint64_t(c[2] & 0x1FFFFF);
    }
    // f(index, squared distance) for the kept points up to `reach` cells from x's.
    template <class F>
    void for_each_within(const Vec3d& x, int reach, F&& f) const {
        const Cell c = cell(x);
        for (int i = -reach; i <= reach; ++i)
            for (int j = -reach; j <= reach; ++j)
                for (int k = -reach; k <= reach; ++k) {
                    const auto it = grid_.find(key({c[0] + i, c[1] + j, c[2] + k}));
                    if (it == grid_.end()) continue;
                    for (std::uint32_t m : it->second) f(m, norm2(kept_.position[m] - x));
                }
    }

    double same_, across_, cell_;
    WallPoints kept_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid_;
};

// Fills the gaps the lattice left: of the candidates not crowded by a kept point, keeps
// the one farthest from its layer's particles, again and again until none is left, so that
// each fill point sits in the middle of its gap. The distances only shrink as points are
// kept, so a candidate whose distance still holds when it comes up is the farthest.
void fill_gaps(SpacedPoints& walls, const std::vector<Candidate>& gaps) {
    std::priority_queue<std::pair<double, std::size_t>> farthest;  // (distance, index): ties go to the later index
    for (std::size_t i = 0; i < gaps.size(); ++i) farthest.push({walls.clearance(gaps[i].x, gaps[i].layer), i});
    while (!farthest.empty()) {
        const auto [distance, i] = farthest.top();
        farthest.pop();
        const Candidate& c = gaps[i];
        if (walls.crowded(c.x, c.layer)) continue;
        const double now = walls.clearance(c.x, c.layer);
        if (now < distance) farthest.push({now, i});
        else walls.add(c);
    }
}

// Where die walls may go: outside the cavity, no nearer to another part of the surface than
// their layer (across a thin wall, inside a concave edge), and not in the inlet's opening.
class WallRegion {
public:
    WallRegion(const SurfaceMesh& mesh, const SurfaceWallOptions& o) : mesh_(mesh), o_(o) {
        if (o.inlet) frame_ = patch_frame(*o.inlet);
    }

    bool admits(const Candidate& c) const {
        if (o_.inlet && in_opening(c.x)) return false;
        return c.depth == 0 || (!mesh_.inside(c.x) && mesh_.nearest(c.x).distance > c.depth - 0.4 * o_.spacing);
    }

private:
    // With heights measured as if the first layer lay on the surface: the patch face strictly
    // inside its rim (points on the rim stay and join the die's walls to the duct's; any inside
    // would stand in the gate, as close as dp/2 to the inlet lattice), and every layer behind
    // the patch up to dp/4 beyond the rim, so that rounding cannot leave walls across the duct
    // mouth.
    bool in_opening(const Vec3d& x) const {
        const double dp = o_.spacing;
        const Vec3d r = x - o_.inlet->centre;
        const double along = dot(r, frame_.n), s = dot(r, frame_.e1), t = dot(r, frame_.e2);
        const bool on_patch = std::abs(along + o_.offset) <= 0.25 * dp && within_patch(*o_.inlet, s, t, 1e-6 * dp);
        const bool behind = along < -o_.offset - 0.25 * dp && within_patch(*o_.inlet, s, t, -0.25 * dp);
        return on_patch || behind;
    }

    const SurfaceMesh& mesh_;
    const SurfaceWallOptions& o_;
    PatchFrame frame_{};
};

// The candidates that `admits` accepts, in their order (tested in parallel: the tests query the mesh).
template <class Admits>
std::vector<Candidate> admitted(const std::vector<Candidate>& in, Admits&& admits) {
    std::vector<char> keep(in.size(), 0);
    for_each_particle_balanced(in.size(), [&](std::size_t i) { keep[i] = admits(in[i]); });
    std::vector<Candidate> out;
    for (std::size_t i = 0; i < in.size(); ++i)
        if (keep[i]) out.push_back(in[i]);
    return out;
}

// A flat patch's lattice frame: axes in its plane along the coordinate axis most nearly in it
// (so that the lattices of axis-aligned faces line up) and the normal cross that, and spacings
// of at most dp that fit a whole number of steps between the sides of the patch's bounding box:
// the rows of a rectangular face run along its edges, where the sharp edges' points are.
struct LatticeFrame {
    Vec3d e1, e2;
    double u0, v0;   // the box's lowest corner
    double su, sv;   // spacings along e1 and e2
};

LatticeFrame lattice_frame(const SurfaceMesh& m, const FlatPatch& p, double dp) {
    const Vec3d& n = p.normal;
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(n[a]) < std::abs(n[axis])) axis = a;
    LatticeFrame f;
    f.e1 = unit_or_zero(Vec3d::unit(axis) - n * n[axis]);
    f.e2 = cross(n, f.e1);
    constexpr double inf = std::numeric_limits<double>::infinity();
    double u1 = -inf, v1 = -inf;
    f.u0 = f.v0 = inf;
    for (std::uint32_t t : p.triangles)
        for (int k = 0; k < 3; ++k) {
            const double u = dot(m.corner(t, k), f.e1), v = dot(m.corner(t, k), f.e2);
            f.u0 = std::min(f.u0, u), u1 = std::max(u1, u);
            f.v0 = std::min(f.v0, v), v1 = std::max(v1, v);
        }
    f.su = (u1 - f.u0) / segments(u1 - f.u0, dp);
    f.sv = (v1 - f.v0) / segments(v1 - f.v0, dp);
    return f;
}

// The lattice points of a flat patch, each placed on the triangle it falls in and moved out to
// depth d along the normal. Odd layers are shifted by half a cell both ways, so that no point
// between two layers is farther than 0.75 dp from a particle (0.87 dp stacked straight).
template <class Add>
void patch_lattice(const SurfaceMesh& m, const FlatPatch& p, double dp, int layer, double d, Add&& add) {
    if (norm2(p.normal) == 0) return;  // a degenerate triangle on its own
    const LatticeFrame f = lattice_frame(m, p, dp);
    if (!(f.su > 0 && f.sv > 0)) return;
    const double shift = 0.5 * (layer % 2);
    for (std::uint32_t t : p.triangles) {
        const Vec3d a = m.corner(t, 0), ab = m.corner(t, 1) - a, ac = m.corner(t, 2) - a, nf = m.face_normal(t);
        // The triangle in lattice units: corner a at (u, v), edges ab and ac as (ub, vb), (uc, vc).
        const double u = (dot(a, f.e1) - f.u0) / f.su - shift, v = (dot(a, f.e2) - f.v0) / f.sv - shift;
        const double ub = dot(ab, f.e1) / f.su, vb = dot(ab, f.e2) / f.sv, uc = dot(ac, f.e1) / f.su, vc = dot(ac, f.e2) / f.sv;
        const double det = ub * vc - uc * vb;
        if (!(std::abs(det) > 0)) continue;
        constexpr double eps = 1e-9;
        const int i0 = int(std::ceil(u + std::min({0.0, ub, uc}) - eps)), i1 = int(std::floor(u + std::max({0.0, ub, uc}) + eps));
        const int j0 = int(std::ceil(v + std::min({0.0, vb, vc}) - eps)), j1 = int(std::floor(v + std::max({0.0, vb, vc}) + eps));
        for (int i = i0; i <= i1; ++i)
            for (int j = j0; j <= j1; ++j) {
                const double du = i - u, dv = j - v;
                const double sb = (du * vc - uc * dv) / det, sc = (ub * dv - du * vb) / det;
                if (sb < -eps || sc < -eps || sb + sc > 1 + eps) continue;
                add(Candidate{a + ab * sb + ac * sc + nf * d, nf, d, layer});
            }
    }
}

// A point on a sharp edge.
struct EdgePoint {
    Vec3d x;
    const MeshEdge* edge;
};

// Points along each feature curve at equal steps of at most dp; the corners at the ends are
// left to the caller.
std::vector<EdgePoint> curve_points(const SurfaceMesh& m, const SurfaceFeatures& f, double dp) {
    std::vector<EdgePoint> out;
    for (const FeatureCurve& c : f.curves) {
        auto vertex = [&](std::size_t i) { return m.vertices[c.vertices[i % c.vertices.size()]]; };
        std::vector<double> at(c.edges.size() + 1, 0);  // arc length at each vertex
        for (std::size_t i = 0; i < c.edges.size(); ++i) at[i + 1] = at[i] + norm(vertex(i + 1) - vertex(i));
        const int steps = segments(at.back(), dp);
        std::size_t seg = 0;
        for (int s = c.closed ? 0 : 1; s < steps; ++s) {
            const double l = at.back() * s / steps;
            while (seg + 1 < c.edges.size() && at[seg + 1] < l) ++seg;
            const double w = at[seg + 1] > at[seg] ? (l - at[seg]) / (at[seg + 1] - at[seg]) : 0;
            out.push_back({vertex(seg) + (vertex(seg + 1) - vertex(seg)) * w, &f.edges[c.edges[seg]]});
        }
    }
    return out;
}

// Points on the arc of radius d round x from direction n0 to n1, evenly spaced at most `step`
// apart along the path that starts and ends `inset` beyond the arc, on the faces' nearest
// lattice rows (0 where those lie on the edge, and the arc's ends with them).
template <class Add>
void arc(const Vec3d& x, const Vec3d& n0, const Vec3d& n1, double d, double step, double inset, int layer, Add&& add) {
    const double length = d * angle_between(n0, n1), path = length + 2 * inset;
    const int n = segments(path, step);
    for (int j = 0; j <= n; ++j) {
        const double along = path * j / n - inset;
        if (along < 0 || along > length) continue;
        const Vec3d dir = slerp(n0, n1, length > 0 ? along / length : 0);
        add(Candidate{x + dir * d, dir, d, layer});
    }
}

// Layer k's point or points, at depth d, for a point x on a sharp edge. The first layer has
// one, moved out along the edge's mean normal (on the edge where d is 0). The layers behind
// have the arc round it where the cavity is convex (the faces' lattice rows along the edge lie
// at its ends, or half a cell in on odd layers) and the offset faces' crease where it is concave.
template <class Add>
void around_sharp_edge(const SurfaceMesh& m, const EdgePoint& p, double dp, int layer, double d, Add&& add) {
    const Vec3d n0 = m.face_normal(p.edge->t0), n1 = m.face_normal(p.edge->t1), mean = unit_or_zero(n0 + n1);
    const double c = dot(n0, n1);
    if (layer == 0) add(Candidate{p.x + mean * d, mean, d, layer});
    else if (p.edge->convex) arc(p.x, n0, n1, d, dp, 0.5 * dp * (layer % 2), layer, add);
    else if (1 + c > 0.1) add(Candidate{p.x + (n0 + n1) * (d / (1 + c)), mean, d, layer});
}

// Layer k, at depth d, at lattice spacing: the corners (first layer only, moved out along
// their mean normal), the sharp edges, then every flat patch.
template <class Add>
void lattice_layer(const SurfaceMesh& m, const SurfaceFeatures& f, const std::vector<EdgePoint>& sharp,
                   const std::vector<Vec3d>& vn, double dp, int layer, double d, Add&& add) {
    if (layer == 0)
        for (std::uint32_t v : f.corners) add(Candidate{m.vertices[v] + vn[v] * d, vn[v], d, layer});
    for (const EdgePoint& p : sharp) around_sharp_edge(m, p, dp, layer, d, add);
    for (const FlatPatch& p : f.patches) patch_lattice(m, p, dp, layer, d, add);
}

// Candidates at most `step` apart over the whole of layer k at depth d: every face moved out
// by d, and behind the first layer arcs round the convex edges and spherical patches round
// their end vertices (the first layer's, at most dp/2 from the surface, are short enough for
// the point of the edge or corner).
template <class Add>
void dense_layer(const SurfaceMesh& m, const std::vector<MeshEdge>& edges, const std::vector<Vec3d>& vn, int layer,
                 double d, double step, Add&& add) {
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        const Vec3d nf = m.face_normal(t), a = m.corner(t, 0) + nf * d;
        const Vec3d ab = m.corner(t, 1) - m.corner(t, 0), ac = m.corner(t, 2) - m.corner(t, 0);
        const int n = segments(std::max({norm(ab), norm(ac), norm(ac - ab)}), step);
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) add(Candidate{a + ab * (double(i) / n) + ac * (double(j) / n), nf, d, layer});
    }
    for (const MeshEdge& e : edges) {
        const Vec3d n0 = m.face_normal(e.t0), n1 = m.face_normal(e.t1);
        const double angle = angle_between(n0, n1);
        if (layer == 0 || !e.convex || segments(d * angle, step) < 2) continue;
        const Vec3d a = m.vertices[e.a], b = m.vertices[e.b];
        const int s = segments(norm(b - a), step);
        for (int i = 0; i <= s; ++i) arc(a + (b - a) * (double(i) / s), n0, n1, d, step, 0, layer, add);
        // Spherical triangles (vertex normal, n0, n1) at both ends close the corners.
        for (std::uint32_t v : {e.a, e.b}) {
            const int q = segments(d * std::max({angle, angle_between(vn[v], n0), angle_between(vn[v], n1)}), step);
            for (int i = 0; i <= q; ++i)
                for (int j = 0; i + j <= q; ++j) {
                    const Vec3d dir = unit_or_zero(vn[v] * double(q - i - j) + n0 * double(i) + n1 * double(j));
                    add(Candidate{m.vertices[v] + dir * d, dir, d, layer});
                }
        }
    }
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

// Walls of the feeding duct: the rim outline moved out to each layer's depth, from the patch
// plane back `length` along the inflow direction.
std::vector<Candidate> duct_walls(const InletPatch3D& p, double length, double dp, int rows, double offset) {
    const PatchFrame f = patch_frame(p);
    const int steps = segments(length, dp);
    std::vector<Candidate> out;
    for (int k = 0; k < rows; ++k) {
        const double d = offset + k * dp;
        for (const RimPoint& r : rim_outline(p, d, dp))
            for (int j = 0; j <= steps; ++j) {
                const Vec3d x = p.centre + f.e1 * r.s + f.e2 * r.t - f.n * (length * j / steps);
                out.push_back({x, f.e1 * r.ns + f.e2 * r.nt, d, k});
            }
    }
    return out;
}

}  // namespace

WallPoints surface_wall_points(const SurfaceMesh& mesh, const SurfaceWallOptions& o) {
    if (!(o.spacing > 0)) throw InputError("surface walls: the particle spacing must be positive");
    if (o.rows < 1) throw InputError("surface walls: at least one wall layer is needed");
    if (!(o.offset >= 0)) throw InputError("surface walls: the first layer's depth cannot be negative");
    const double dp = o.spacing;
    auto depth = [&](int k) { return o.offset + k * dp; };
    const SurfaceFeatures f = surface_features(mesh);
    const std::vector<EdgePoint> sharp = curve_points(mesh, f, dp);
    const auto vn = mesh.vertex_normals();
    const WallRegion region(mesh, o);
    SpacedPoints walls(same_layer * dp, across_layers * dp);

    // The lattice of every layer, then the duct's walls, each point kept unless an earlier one is too close.
    std::vector<Candidate> lattice;
    for (int k = 0; k < o.rows; ++k)
        lattice_layer(mesh, f, sharp, vn, dp, k, depth(k), [&](const Candidate& c) { lattice.push_back(c); });
    for (const Candidate& c : admitted(lattice, [&](const Candidate& c) { return region.admits(c); })) walls.add_unless_crowded(c);
    if (o.inlet && o.duct_length > 0)
        for (const Candidate& c : admitted(duct_walls(*o.inlet, o.duct_length, dp, o.rows, o.offset),
                                           [&](const Candidate& c) { return !mesh.inside(c.x); }))
            walls.add_unless_crowded(c);

    // The gaps the lattice leaves along edges, between patches and on curved faces, filled from
    // dense candidates (only those in a gap pay for the mesh queries).
    std::vector<Candidate> gaps;
    for (int k = 0; k < o.rows; ++k)
        dense_layer(mesh, f.edges, vn, k, depth(k), fill_step * dp, [&](const Candidate& c) {
            if (!walls.crowded(c.x, c.layer)) gaps.push_back(c);
        });
    fill_gaps(walls, admitted(gaps, [&](const Candidate& c) { return region.admits(c); }));
    return walls.take();
}

}  // namespace sphcast
