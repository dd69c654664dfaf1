#include "sphcast/pictures/projection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sphcast {

namespace {

// Light that reaches surfaces turned away from the viewer, so they stay distinguishable
// from the dark outlines.
constexpr double ambient = 0.35;

struct ScreenBasis {
    Vec3d right, up, forward;
};

Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

ScreenBasis basis(const OrthoView& view) {
    const double len = norm(view.direction);
    if (!(len > 0)) throw std::invalid_argument("orthographic view: zero view direction");
    const Vec3d forward = view.direction * (1.0 / len);
    const Vec3d side = cross(forward, view.up);
    const double side_len = norm(side);
    if (!(side_len > 1e-12 * norm(view.up))) throw std::invalid_argument("orthographic view: up vector parallel to the view direction");
    const Vec3d right = side * (1.0 / side_len);
    return {right, cross(right, forward), forward};
}

ScreenPoint project(const ScreenBasis& b, const Vec3d& p) { return {dot(p, b.right), dot(p, b.up), dot(p, b.forward)}; }

}  // namespace

ScreenPoint project_orthographic(const OrthoView& view, const Vec3d& p) { return project(basis(view), p); }

std::vector<ScreenPoint> project_orthographic(const OrthoView& view, const std::vector<Vec3d>& points) {
    const ScreenBasis b = basis(view);
    std::vector<ScreenPoint> out;
    out.reserve(points.size());
    for (const Vec3d& p : points) out.push_back(project(b, p));
    return out;
}

std::vector<Polyline> project_polylines(const OrthoView& view, const std::vector<std::vector<Vec3d>>& lines) {
    const ScreenBasis b = basis(view);
    std::vector<Polyline> out;
    out.reserve(lines.size());
    for (const auto& line : lines) {
        Polyline& flat = out.emplace_back();
        for (const Vec3d& p : line) {
            const ScreenPoint s = project(b, p);
            flat.push_back({{s.x, s.y}});
        }
    }
    return out;
}

double lambert_shade(const OrthoView& view, const Vec3d& normal) {
    const double n = norm(normal) * norm(view.direction);
    if (!(n > 0)) return ambient;
    const double facing = std::max(0.0, -dot(normal, view.direction) / n);
    return ambient + (1.0 - ambient) * facing;
}

std::vector<double> depth_shade(const std::vector<double>& depth) {
    std::vector<double> out(depth.size(), 1.0);
    if (depth.empty()) return out;
    const auto [lo, hi] = std::minmax_element(depth.begin(), depth.end());
    const double span = *hi - *lo;
    if (!(span > 0)) return out;
    for (std::size_t i = 0; i < depth.size(); ++i) out[i] = 1.0 - (1.0 - ambient) * (depth[i] - *lo) / span;
    return out;
}

PlotFrame projected_frame(const OrthoView& view, const std::vector<Vec3d>& positions,
                          const std::vector<double>& values, const std::vector<Vec3d>& normals) {
    if (values.size() != positions.size() || (!normals.empty() && normals.size() != positions.size()))
        throw std::invalid_argument("projected frame: values and normals need one entry per position");
    const std::vector<ScreenPoint> screen = project_orthographic(view, positions);
    PlotFrame frame;
    frame.discs.reserve(screen.size());
    frame.depth.reserve(screen.size());
    for (std::size_t i = 0; i < screen.size(); ++i) {
        frame.discs.push_back({screen[i].x, screen[i].y, values[i]});
        frame.depth.push_back(screen[i].depth);
    }
    if (normals.empty()) {
        frame.shade = depth_shade(frame.depth);
    } else {
        frame.shade.reserve(normals.size());
        for (const Vec3d& n : normals) frame.shade.push_back(lambert_shade(view, n));
    }
    return frame;
}

}  // namespace sphcast
