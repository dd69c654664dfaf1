#pragma once
// Orthographic views of 3D content for the 2D picture writers: screen coordinates plus a
// depth for the painter's algorithm, and simple shading so the discs read as a volume.
#include <array>
#include <vector>

#include "sphcast/pictures/plot_frame.hpp"

namespace sphcast {

struct OrthoView {
    Vec3d direction{{0, 0, -1}};  // from the viewer into the scene (any length but zero)
    Vec3d up{{0, 1, 0}};          // becomes the picture's vertical; not parallel to direction
};

// The view of a case's output.view_direction and output.view_up.
inline OrthoView ortho_view(const std::array<double, 3>& direction, const std::array<double, 3>& up) {
    OrthoView v;
    for (int a = 0; a < 3; ++a) { v.direction[a] = direction[a]; v.up[a] = up[a]; }
    return v;
}

struct ScreenPoint {
    double x = 0, y = 0;  // world units along the picture's right and up axes
    double depth = 0;     // along the view direction: larger is farther
};

// Throw std::invalid_argument for a zero direction or an up vector parallel to it.
ScreenPoint project_orthographic(const OrthoView& view, const Vec3d& p);
std::vector<ScreenPoint> project_orthographic(const OrthoView& view, const std::vector<Vec3d>& points);
std::vector<Polyline> project_polylines(const OrthoView& view, const std::vector<std::vector<Vec3d>>& lines);

// Brightness factor for a surface with this normal (any length), lit from the viewer:
// 1 facing the viewer, down to a floor of ambient light when edge-on or facing away.
double lambert_shade(const OrthoView& view, const Vec3d& normal);
// Without normals: nearer is brighter, from 1 at the nearest depth to the ambient floor at
// the farthest, which separates layers of particles behind one another.
std::vector<double> depth_shade(const std::vector<double>& depth);

// Depth-sorted shaded discs for a 3D particle set: x, y, value, depth and shade filled in
// (shade from normals when given, one per point, else from depth); the caller adds radius,
// range, labels and outlines. Throws std::invalid_argument on mismatched sizes.
PlotFrame projected_frame(const OrthoView& view, const std::vector<Vec3d>& positions,
                          const std::vector<double>& values, const std::vector<Vec3d>& normals = {});

}  // namespace sphcast
