#include "sphcast/geometry/surface_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sphcast/geometry/edge_table.hpp"

namespace sphcast {
namespace {

// Oblique, mutually far-apart ray directions: axis-aligned rays would graze the faces and
// edges of axis-aligned CAD models and lattice points exactly.
const std::array<Vec3d, 3> ray_directions = {{
    {{0.8192, 0.4213, 0.3893}},
    {{-0.3391, 0.8711, 0.3553}},
    {{-0.2873, -0.3317, 0.8985}},
}};

// Fills bins in two passes (count, then place) from each item's inclusive cell range.
template <typename Range>
TriangleBins bin_triangles(std::size_t cells, std::uint32_t count, Range&& range) {
    TriangleBins b;
    b.start.assign(cells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::uint32_t> fill;
        if (pass == 1) {
            for (std::size_t c = 0; c < cells; ++c) b.start[c + 1] += b.start[c];
            b.items.resize(b.start[cells]);
            fill.assign(b.start.begin(), b.start.end() - 1);
        }
        for (std::uint32_t t = 0; t < count; ++t)
            range(t, [&](std::size_t c) {
                if (pass == 0) ++b.start[c + 1];
                else b.items[fill[c]++] = t;
            });
    }
    return b;
}

int cell_of(double x, double lo, double cell, int n) {
    return std::clamp(int(std::floor((x - lo) / cell)), 0, n - 1);
}

RayFrame make_frame(const SurfaceMesh& mesh, const Vec3d& dir) {
    RayFrame f;
    f.w = unit_or_zero(dir);
    f.u = unit_or_zero(cross(f.w, std::fabs(f.w[2]) < 0.9 ? Vec3d::unit(2) : Vec3d::unit(0)));
    f.v = cross(f.w, f.u);
    f.local.reserve(mesh.vertices.size());
    double hi_u = -1e300, hi_v = -1e300;
    f.lo_u = f.lo_v = 1e300;
    for (const Vec3d& x : mesh.vertices) {
        f.local.push_back({{dot(x, f.u), dot(x, f.v), dot(x, f.w)}});
        f.lo_u = std::min(f.lo_u, f.local.back()[0]); hi_u = std::max(hi_u, f.local.back()[0]);
        f.lo_v = std::min(f.lo_v, f.local.back()[1]); hi_v = std::max(hi_v, f.local.back()[1]);
    }
    auto extent = [&](std::uint32_t t, double& u0, double& u1, double& v0, double& v1) {
        u0 = v0 = 1e300;
        u1 = v1 = -1e300;
        for (std::uint32_t k : mesh.triangles[t]) {
            u0 = std::min(u0, f.local[k][0]); u1 = std::max(u1, f.local[k][0]);
            v0 = std::min(v0, f.local[k][1]); v1 = std::max(v1, f.local[k][1]);
        }
    };
    // Cells about as wide as the triangles' mean extent across the ray, so that a triangle
    // lies in about four: the whole surface folds over the plane several times, and cells
    // sized by the plane's area alone held each triangle some 25 times (54 MB of bins for
    // die_model2 at dp = 0.75 mm). At least one cell per two triangles' share of the plane,
    // at most 2048 along a side. Which triangles a ray tests, and so its count, stays exact.
    const double eu = std::max(hi_u - f.lo_u, 1e-300), ev = std::max(hi_v - f.lo_v, 1e-300);
    const std::uint32_t count = std::uint32_t(mesh.triangles.size());
    double span = 0;
    for (std::uint32_t t = 0; t < count; ++t) {
        double u0, u1, v0, v1;
        extent(t, u0, u1, v0, v1);
        span += std::max(u1 - u0, v1 - v0);
    }
    span /= std::max<std::uint32_t>(count, 1);
    f.cell = std::max({std::sqrt(eu * ev / (2.0 * std::max<std::uint32_t>(count, 1))), span, eu / 2048, ev / 2048});
    f.nu = std::max(1, int(std::ceil(eu / f.cell)));
    f.nv = std::max(1, int(std::ceil(ev / f.cell)));
    f.bins = bin_triangles(std::size_t(f.nu) * f.nv, count, [&](std::uint32_t t, auto&& put) {
        double u0, u1, v0, v1;
        extent(t, u0, u1, v0, v1);
        const int i0 = cell_of(u0, f.lo_u, f.cell, f.nu), i1 = cell_of(u1, f.lo_u, f.cell, f.nu);
        const int j0 = cell_of(v0, f.lo_v, f.cell, f.nv), j1 = cell_of(v1, f.lo_v, f.cell, f.nv);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) put(std::size_t(j) * f.nu + i);
    });
    return f;
}

double orient2(const Vec3d& a, const Vec3d& b, double pu, double pv) {
    return (b[0] - a[0]) * (pv - a[1]) - (b[1] - a[1]) * (pu - a[0]);
}

}  // namespace

int RayFrame::crossings(const SurfaceMesh& mesh, const Vec3d& p) const {
    const double pu = dot(p, u), pv = dot(p, v), pw = dot(p, w);
    const int i = int(std::floor((pu - lo_u) / cell)), j = int(std::floor((pv - lo_v) / cell));
    if (i < 0 || j < 0 || i >= nu || j >= nv) return 0;
    const std::size_t c = std::size_t(j) * nu + i;
    int sum = 0;
    for (std::uint32_t n = bins.start[c]; n < bins.start[c + 1]; ++n) {
        const Triangle& t = mesh.triangles[bins.items[n]];
        const Vec3d &a = local[t[0]], &b = local[t[1]], &cc = local[t[2]];
        const double ea = orient2(b, cc, pu, pv), eb = orient2(cc, a, pu, pv), ec = orient2(a, b, pu, pv);
        const bool pos = ea >= 0 && eb >= 0 && ec >= 0, neg = ea <= 0 && eb <= 0 && ec <= 0;
        const double s = ea + eb + ec;
        if (!(pos || neg) || s == 0) continue;
        const double hit_w = (ea * a[2] + eb * b[2] + ec * cc[2]) / s;
        if (hit_w > pw) sum += s > 0 ? 1 : -1;
    }
    return sum;
}

SurfaceIndex::SurfaceIndex(const SurfaceMesh& mesh) : mesh_(mesh) {
    for (int r = 0; r < 3; ++r) rays_[r] = make_frame(mesh, ray_directions[r]);
    build_nearest_bins();
    build_pseudo_normals();
}

bool SurfaceIndex::inside(const Vec3d& p) const {
    int votes = 0;
    for (const RayFrame& f : rays_) votes += f.crossings(mesh_, p) > 0;
    return votes >= 2;
}

void SurfaceIndex::build_nearest_bins() {
    const Box3 box = mesh_.bounds();
    const Vec3d ext = box.size();
    const double longest = std::max({ext[0], ext[1], ext[2], 1e-300});
    const double fill = std::max(ext[0], longest * 1e-3) * std::max(ext[1], longest * 1e-3) * std::max(ext[2], longest * 1e-3);
    // About one triangle per cell, at most 256 cells along a side.
    cell_ = std::max(std::cbrt(fill / std::max<std::size_t>(mesh_.triangles.size(), 1)), longest / 256);
    lo_ = box.min;
    for (int a = 0; a < 3; ++a) n_[a] = std::max(1, int(std::ceil(ext[a] / cell_)));
    const std::size_t cells = std::size_t(n_[0]) * n_[1] * n_[2];
    bins_ = bin_triangles(cells, std::uint32_t(mesh_.triangles.size()), [&](std::uint32_t t, auto&& put) {
        Vec3d lo = mesh_.corner(t, 0), hi = lo;
        for (int k = 1; k < 3; ++k) { lo = min_of(lo, mesh_.corner(t, k)); hi = max_of(hi, mesh_.corner(t, k)); }
        std::array<int, 3> i0, i1;
        for (int a = 0; a < 3; ++a) { i0[a] = cell_of(lo[a], lo_[a], cell_, n_[a]); i1[a] = cell_of(hi[a], lo_[a], cell_, n_[a]); }
        for (int k = i0[2]; k <= i1[2]; ++k)
            for (int j = i0[1]; j <= i1[1]; ++j)
                for (int i = i0[0]; i <= i1[0]; ++i) put((std::size_t(k) * n_[1] + j) * n_[0] + i);
    });
}

void SurfaceIndex::build_pseudo_normals() {
    const std::size_t nt = mesh_.triangles.size();
    vertex_normal_ = mesh_.vertex_normals();
    edge_normal_.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) edge_normal_[t].fill(mesh_.face_normal(t));
    const auto uses = sorted_edge_uses(mesh_.triangles);
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
        if (j - i != 2) return;
        const EdgeUse &x = uses[i], &y = uses[i + 1];
        const Vec3d n = unit_or_zero(mesh_.face_normal(x.triangle) + mesh_.face_normal(y.triangle));
        edge_normal_[x.triangle][x.side] = n;
        edge_normal_[y.triangle][y.side] = n;
    });
}

Vec3d SurfaceIndex::feature_normal(std::uint32_t t, const TrianglePoint& q) const {
    switch (q.feature) {
        case TriangleFeature::vertex: return vertex_normal_[mesh_.triangles[t][q.index]];
        case TriangleFeature::edge: return edge_normal_[t][q.index];
        default: return mesh_.face_normal(t);
    }
}

NearestPoint SurfaceIndex::nearest(const Vec3d& p) const {
    NearestPoint best;
    double best2 = std::numeric_limits<double>::infinity();
    if (mesh_.triangles.empty()) return best;
    // q: p clamped into the grid box; no point of the box is nearer to p than
    // sqrt(|p - q|^2 + |q - x|^2), which bounds each further shell of cells.
    std::array<int, 3> c;
    double off2 = 0;
    for (int a = 0; a < 3; ++a) {
        const double q = std::clamp(p[a], lo_[a], lo_[a] + n_[a] * cell_);
        off2 += (p[a] - q) * (p[a] - q);
        c[a] = cell_of(q, lo_[a], cell_, n_[a]);
    }
    auto visit = [&](int i, int j, int k) {
        if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) return;
        const std::size_t cell = (std::size_t(k) * n_[1] + j) * n_[0] + i;
        for (std::uint32_t n = bins_.start[cell]; n < bins_.start[cell + 1]; ++n) {
            const std::uint32_t t = bins_.items[n];
            const TrianglePoint q = closest_on_triangle(p, mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2));
            const double d2 = norm2(q.point - p);
            if (d2 < best2) {
                best2 = d2;
                best.point = q.point;
                best.normal = feature_normal(t, q);
                best.triangle = t;
            }
        }
    };
    const int rmax = std::max({n_[0], n_[1], n_[2]});
    for (int r = 0; r <= rmax; ++r) {
        for (int di = -r; di <= r; ++di)
            for (int dj = -r; dj <= r; ++dj) {
                if (std::abs(di) == r || std::abs(dj) == r) {
                    for (int dk = -r; dk <= r; ++dk) visit(c[0] + di, c[1] + dj, c[2] + dk);
                } else {
                    visit(c[0] + di, c[1] + dj, c[2] - r);
                    if (r > 0) visit(c[0] + di, c[1] + dj, c[2] + r);
                }
            }
        const double reach = r * cell_;
        if (best2 <= off2 + reach * reach) break;
    }
    best.distance = std::sqrt(best2);
    return best;
}

}  // namespace sphcast
