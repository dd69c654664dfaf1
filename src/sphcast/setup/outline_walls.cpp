#include "sphcast/setup/outline_walls.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/offset.hpp"

namespace sphcast {
namespace {

// Turns sharper than this split a layer, so a corner gets a particle of its own.
constexpr double sharp_turn = 0.5236;  // 30 degrees

void check_arguments(const Outline2D& o, double dp, int rows, double duct_length) {
    if (!(dp > 0)) throw InputError("wall particles: the spacing dp must be positive");
    if (rows < 1) throw InputError("wall particles: at least one row of wall particles is needed, got " + std::to_string(rows));
    if (!(duct_length >= 0)) throw InputError("wall particles: the duct length must not be negative");
    if (duct_length > 0 && !o.inlet)
        throw InputError("wall particles: a feeding duct needs an inlet, and the outline has none");
}

// The outline's walls, the inlet path extended at both ends by the duct walls (which keeps the
// corners at the inlet ends part of one path, so they get the same corner treatment).
std::vector<Polyline2> wall_paths(const Outline2D& o, double duct_length) {
    std::vector<Polyline2> paths;
    for (std::size_t i = 0; i < o.walls.size(); ++i) {
        if (o.walls[i].size() < 2) continue;
        Polyline2 p{o.walls[i], o.wall_closed[i]};
        if (!p.closed && duct_length > 0) {
            const Vec2d back = o.inlet->normal * duct_length;
            p.points.insert(p.points.begin(), o.inlet->b - back);
            p.points.push_back(o.inlet->a - back);
        }
        paths.push_back(std::move(p));
    }
    return paths;
}

// Brute force over every segment: set-up runs once, and die outlines have hundreds of segments.
WallPoint nearest(const std::vector<Polyline2>& paths, const Vec2d& x) {
    WallPoint best;
    best.distance = std::numeric_limits<double>::infinity();
    for (const Polyline2& p : paths) {
        const WallPoint w = nearest_on_path(p.points, p.closed, x);
        if (w.distance < best.distance) best = w;
    }
    return best;
}

double turn_at(const std::vector<Vec2d>& v, std::size_t i) {
    const Vec2d d0 = v[i] - v[i - 1], d1 = v[i + 1] - v[i];
    return std::abs(std::atan2(cross(d0, d1), dot(d0, d1)));
}

// Points from v.front() along v at equal arc-length steps of at most dp; the end is left
// to the caller (it starts the next stretch).
void along(const std::vector<Vec2d>& v, std::size_t first, std::size_t last, double dp, std::vector<Vec2d>& out) {
    double length = 0;
    for (std::size_t i = first; i < last; ++i) length += norm(v[i + 1] - v[i]);
    const int n = std::max(1, int(std::ceil(length / dp * (1 - 1e-12))));
    std::size_t i = first;
    double walked = 0;  // arc length up to v[i]
    for (int j = 0; j < n; ++j) {
        const double s = length * j / n;
        while (i + 1 < last && walked + norm(v[i + 1] - v[i]) < s) walked += norm(v[i + 1] - v[i]), ++i;
        const double e = norm(v[i + 1] - v[i]);
        out.push_back(e > 0 ? v[i] + (v[i + 1] - v[i]) * ((s - walked) / e) : v[i]);
    }
}

// Stretch ends: the part's ends and its sharp corners, skipping corners that would leave a
// stretch shorter than dp (its two ends would crowd each other).
std::vector<std::size_t> stretch_ends(const std::vector<Vec2d>& v, double dp) {
    std::vector<std::size_t> ends{0};
    double since = 0;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        since += norm(v[i] - v[i - 1]);
        if (turn_at(v, i) > sharp_turn && since >= dp) {
            ends.push_back(i);
            since = 0;
        }
    }
    ends.push_back(v.size() - 1);
    return ends;
}

// A closed part as an open one that starts and ends at its sharpest corner.
std::vector<Vec2d> opened(const Polyline2& part) {
    const auto& p = part.points;
    const std::size_t n = p.size();
    std::size_t start = 0;
    double sharpest = -1;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2d d0 = p[i] - p[(i + n - 1) % n], d1 = p[(i + 1) % n] - p[i];
        const double t = std::abs(std::atan2(cross(d0, d1), dot(d0, d1)));
        if (t > sharpest + 1e-12) sharpest = t, start = i;
    }
    std::vector<Vec2d> v;
    for (std::size_t k = 0; k <= n; ++k) v.push_back(p[(start + k) % n]);
    return v;
}

std::vector<Vec2d> resample(const Polyline2& part, double dp) {
    const std::vector<Vec2d> v = part.closed ? opened(part) : part.points;
    std::vector<Vec2d> out;
    if (v.size() < 2) return v;
    const auto ends = stretch_ends(v, dp);
    for (std::size_t s = 0; s + 1 < ends.size(); ++s) along(v, ends[s], ends[s + 1], dp, out);
    if (!part.closed) out.push_back(v.back());
    return out;
}

// Keeps the particles at least `gap` apart, first come first kept: a hash of cells of size gap.
class SpacingGrid {
public:
    explicit SpacingGrid(double gap) : gap_(gap) {}

    bool crowded(const Vec2d& x) const {
        const auto [i, j] = cell(x);
        for (std::int64_t di = -1; di <= 1; ++di)
            for (std::int64_t dj = -1; dj <= 1; ++dj) {
                const auto it = cells_.find(key(i + di, j + dj));
                if (it == cells_.end()) continue;
                for (const Vec2d& y : it->second)
                    if (norm(y - x) < gap_) return true;
            }
        return false;
    }
    void add(const Vec2d& x) {
        const auto [i, j] = cell(x);
        cells_[key(i, j)].push_back(x);
    }

private:
    std::pair<std::int64_t, std::int64_t> cell(const Vec2d& x) const {
        return {std::int64_t(std::floor(x[0] / gap_)), std::int64_t(std::floor(x[1] / gap_))};
    }
    static std::int64_t key(std::int64_t i, std::int64_t j) { return (i << 32) ^ (j & 0xffffffff); }

    double gap_;
    std::unordered_map<std::int64_t, std::vector<Vec2d>> cells_;
};

// Moves x radially from its nearest wall point to exactly distance h: resampled points on
// chords of a layer's corner arcs sit a little nearer than h.
Vec2d onto_layer(const std::vector<Polyline2>& paths, Vec2d x, double h) {
    for (int i = 0; i < 2; ++i) {
        const WallPoint w = nearest(paths, x);
        if (w.distance == 0) return x;
        x = w.point + (x - w.point) * (h / w.distance);
    }
    return x;
}

std::vector<Vec2d> duct_region(const Outline2D& o, double duct_length) {
    if (duct_length <= 0) return {};
    const Vec2d back = o.inlet->normal * duct_length;
    return {o.inlet->a, o.inlet->b, o.inlet->b - back, o.inlet->a - back};
}

}  // namespace

std::vector<WallParticle2> place_outline_walls(const Outline2D& outline, double dp, int rows, double duct_length) {
    check_arguments(outline, dp, rows, duct_length);
    const std::vector<Polyline2> paths = wall_paths(outline, duct_length);
    const std::vector<Vec2d> duct = duct_region(outline, duct_length);
    auto in_fluid = [&](const Vec2d& x) { return outline.inside(x) || (!duct.empty() && inside_loop(duct, x)); };
    std::vector<WallParticle2> out;
    SpacingGrid grid(0.5 * dp);
    for (int k = 0; k < rows; ++k) {
        const double h = k * dp;
        // A layer point belongs where the walls are exactly h away: nearer means it lies in a
        // fold of the offset (a corner or a narrow feature another wall's layers cover).
        auto keep = [&](const Vec2d& x) {
            return std::abs(nearest(paths, x).distance - h) <= 1e-6 * dp && (k == 0 || !in_fluid(x));
        };
        for (const Polyline2& path : paths)
            for (const Polyline2& part : kept_parts(raw_offset(path, h, dp / 8), dp / 4, keep))
                for (const Vec2d& raw : resample(part, dp)) {
                    const Vec2d x = k == 0 ? raw : onto_layer(paths, raw, h);
                    if (grid.crowded(x)) continue;
                    grid.add(x);
                    const WallPoint w = nearest(paths, x);
                    out.push_back({x, w.normal, w.distance});
                }
    }
    return out;
}

}  // namespace sphcast
