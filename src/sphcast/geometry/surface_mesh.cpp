#include "sphcast/geometry/surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/edge_table.hpp"
#include "sphcast/geometry/surface_index.hpp"
#include "sphcast/geometry/triangle.hpp"

namespace sphcast {

struct SurfaceIndexSlot::State {
    std::once_flag once;
    std::unique_ptr<SurfaceIndex> index;
};

SurfaceIndexSlot::SurfaceIndexSlot() : state_(std::make_unique<State>()) {}
SurfaceIndexSlot::SurfaceIndexSlot(const SurfaceIndexSlot&) : SurfaceIndexSlot() {}
SurfaceIndexSlot& SurfaceIndexSlot::operator=(const SurfaceIndexSlot&) { reset(); return *this; }
SurfaceIndexSlot::~SurfaceIndexSlot() = default;
void SurfaceIndexSlot::reset() { state_ = std::make_unique<State>(); }

const SurfaceIndex& SurfaceIndexSlot::get(const SurfaceMesh& mesh) const {
    std::call_once(state_->once, [&] { state_->index = std::make_unique<SurfaceIndex>(mesh); });
    return *state_->index;
}

Vec3d SurfaceMesh::face_normal(std::uint32_t t) const {
    return unit_or_zero(cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0)));
}

double SurfaceMesh::triangle_area(std::uint32_t t) const {
    return 0.5 * norm(cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0)));
}

double SurfaceMesh::volume() const {
    // Tetrahedra from the bounding-box centre rather than the origin, to keep the
    // cancelling terms small for a model far from the origin.
    const Box3 b = bounds();
    const Vec3d o = (b.min + b.max) * 0.5;
    double v = 0;
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        v += dot(corner(t, 0) - o, cross(corner(t, 1) - o, corner(t, 2) - o));
    return v / 6;
}

double SurfaceMesh::area() const {
    double a = 0;
    for (std::uint32_t t = 0; t < triangles.size(); ++t) a += triangle_area(t);
    return a;
}

Box3 SurfaceMesh::bounds() const {
    if (vertices.empty()) return {};
    Box3 b{vertices[0], vertices[0]};
    for (const Vec3d& x : vertices) { b.min = min_of(b.min, x); b.max = max_of(b.max, x); }
    return b;
}

double SurfaceMesh::longest_edge() const {
    double l = 0;
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) l = std::max(l, norm(corner(t, (k + 1) % 3) - corner(t, k)));
    return l;
}

std::vector<Vec3d> SurfaceMesh::vertex_normals() const {
    std::vector<Vec3d> out(vertices.size());
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        const Vec3d n = face_normal(t);
        for (int k = 0; k < 3; ++k) {
            const Vec3d e1 = unit_or_zero(corner(t, (k + 1) % 3) - corner(t, k));
            const Vec3d e2 = unit_or_zero(corner(t, (k + 2) % 3) - corner(t, k));
            out[triangles[t][k]] += n * std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
        }
    }
    for (Vec3d& n : out) n = unit_or_zero(n);
    return out;
}

std::vector<BadEdge> SurfaceMesh::bad_edges(std::size_t max_reported, std::size_t* total) const {
    std::vector<BadEdge> out;
    std::size_t count = 0;
    const auto uses = sorted_edge_uses(triangles);
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
        if (j - i == 2) return;
        ++count;
        if (out.size() < max_reported)
            out.push_back({vertices[std::uint32_t(uses[i].key >> 32)], vertices[std::uint32_t(uses[i].key)], int(j - i)});
    });
    if (total) *total = count;
    return out;
}

bool SurfaceMesh::closed() const {
    std::size_t n = 0;
    bad_edges(0, &n);
    return n == 0 && !triangles.empty();
}

namespace {

struct Neighbour {
    std::uint32_t triangle = UINT32_MAX;
    bool same_direction = false;  // both triangles run along the edge the same way: one must flip
};

std::vector<std::array<Neighbour, 3>> manifold_neighbours(const std::vector<Triangle>& triangles) {
    std::vector<std::array<Neighbour, 3>> nb(triangles.size());
    const auto uses = sorted_edge_uses(triangles);
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
        if (j - i != 2) return;
        const EdgeUse &x = uses[i], &y = uses[i + 1];
        const bool same = x.forward == y.forward;
        nb[x.triangle][x.side] = {y.triangle, same};
        nb[y.triangle][y.side] = {x.triangle, same};
    });
    return nb;
}

// Connected shells (across manifold edges) with flips that make each consistent; -1 when
// some shell cannot be made consistent (a Moebius-like surface).
int consistent_shells(const std::vector<Triangle>& triangles, std::vector<int>& shell, std::vector<char>& flip) {
    const auto nb = manifold_neighbours(triangles);
    shell.assign(triangles.size(), -1);
    flip.assign(triangles.size(), 0);
    int shells = 0;
    std::vector<std::uint32_t> stack;
    for (std::uint32_t seed = 0; seed < triangles.size(); ++seed) {
        if (shell[seed] >= 0) continue;
        shell[seed] = shells;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const std::uint32_t t = stack.back();
            stack.pop_back();
            for (const Neighbour& n : nb[t]) {
                if (n.triangle == UINT32_MAX) continue;
                const char want = char(flip[t] ^ n.same_direction);
                if (shell[n.triangle] < 0) {
                    shell[n.triangle] = shells;
                    flip[n.triangle] = want;
                    stack.push_back(n.triangle);
                } else if (flip[n.triangle] != want) {
                    return -1;
                }
            }
        }
        ++shells;
    }
    return shells;
}

double shell_winding(const SurfaceMesh& m, const std::vector<int>& shell, int s, const Vec3d& p) {
    double w = 0;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
        if (shell[t] == s) w += solid_angle(p, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2));
    return w / (4 * std::numbers::pi);
}

}  // namespace

void SurfaceMesh::orient_outward() {
    std::vector<int> shell;
    std::vector<char> flip;
    const int shells = consistent_shells(triangles, shell, flip);
    if (shells < 0)
        throw InputError("the surface cannot be oriented consistently (it is one-sided, like a Moebius strip)");
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        if (flip[t]) std::swap(triangles[t][1], triangles[t][2]);
    // A shell inside an odd number of others bounds a void or a core: its normals point
    // into it, which is out of the cavity.
    std::vector<double> vol(shells, 0.0);
    std::vector<std::uint32_t> first(shells, UINT32_MAX);
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        vol[shell[t]] += dot(corner(t, 0), cross(corner(t, 1), corner(t, 2)));
        first[shell[t]] = std::min(first[shell[t]], t);
    }
    std::vector<char> reverse(shells, 0);
    for (int s = 0; s < shells; ++s) {
        const std::uint32_t t = first[s];
        const Vec3d probe = (corner(t, 0) + corner(t, 1) + corner(t, 2)) * (1.0 / 3);
        int depth = 0;
        for (int o = 0; o < shells; ++o)
            if (o != s && std::fabs(shell_winding(*this, shell, o, probe)) > 0.5) ++depth;
        reverse[s] = (vol[s] > 0) != (depth % 2 == 0);
    }
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        if (reverse[shell[t]]) std::swap(triangles[t][1], triangles[t][2]);
    reindex();
}

double SurfaceMesh::winding_number(const Vec3d& p) const {
    double w = 0;
    for (std::uint32_t t = 0; t < triangles.size(); ++t) w += solid_angle(p, corner(t, 0), corner(t, 1), corner(t, 2));
    return w / (4 * std::numbers::pi);
}

bool SurfaceMesh::inside(const Vec3d& p) const { return index_.get(*this).inside(p); }

NearestPoint SurfaceMesh::nearest(const Vec3d& p) const { return index_.get(*this).nearest(p); }

}  // namespace sphcast
