#include "sphcast/geometry/inlet_patch.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

std::string mm(const Vec3d& x) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f) mm", x[0] * 1e3, x[1] * 1e3, x[2] * 1e3);
    return buf;
}

std::string dir(const Vec3d& x) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", x[0] + 0.0, x[1] + 0.0, x[2] + 0.0);  // + 0.0: no "-0.000"
    return buf;
}

std::string len_mm(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f mm", x * 1e3);
    return buf;
}

// Points around the rim: the corners and side midpoints, or 12 points on the circle.
std::vector<Vec3d> rim_points(const InletPatch3D& p) {
    const PatchFrame f = patch_frame(p);
    std::vector<Vec3d> rim;
    if (p.shape == InletPatch3D::Shape::circle) {
        for (int k = 0; k < 12; ++k) {
            const double a = 2 * std::numbers::pi * k / 12;
            rim.push_back(p.centre + f.e1 * (p.radius * std::cos(a)) + f.e2 * (p.radius * std::sin(a)));
        }
        return rim;
    }
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            if (i != 0 || j != 0) rim.push_back(p.centre + f.e1 * (0.5 * i * p.width) + f.e2 * (0.5 * j * p.height));
    return rim;
}

void check_size(const InletPatch3D& p, double dp, const std::string& file) {
    const bool circle = p.shape == InletPatch3D::Shape::circle;
    const double narrow = circle ? 2 * p.radius : std::fmin(p.width, p.height);
    if (narrow < 3 * dp)
        throw InputError(file + ": the inlet patch is " + len_mm(narrow) + (circle ? " across" : " wide") +
                         ", narrower than 3 particle spacings (" + len_mm(3 * dp) +
                         "): make it wider or the particle spacing smaller");
}

void check_on_surface(const SurfaceMesh& m, const InletPatch3D& p, double dp, const std::string& file) {
    const NearestPoint c = m.nearest(p.centre);
    if (c.distance > dp)
        throw InputError(file + ": the inlet centre " + mm(p.centre) + " is " + len_mm(c.distance) +
                         " from the cavity surface (more than one particle spacing); the nearest surface point is " +
                         mm(c.point) + ": move the centre onto the surface");
    for (const Vec3d& x : rim_points(p)) {
        const NearestPoint r = m.nearest(x);
        if (r.distance > dp)
            throw InputError(file + ": the inlet patch reaches off the cavity surface at " + mm(x) + " (" +
                             len_mm(r.distance) + " from it): make the patch smaller or move it within one face");
    }
}

void check_direction(const SurfaceMesh& m, const InletPatch3D& p, double dp, const std::string& file) {
    const PatchFrame f = patch_frame(p);
    const NearestPoint c = m.nearest(p.centre);
    if (dot(f.n, c.normal) >= 0 || !m.inside(p.centre + f.n * dp))
        throw InputError(file + ": the inlet normal " + dir(f.n) + " at " + mm(p.centre) +
                         " points out of the cavity (the outward surface normal there is " + dir(c.normal) +
                         "); the normal must point into the cavity, e.g. " + dir(-c.normal));
}

}  // namespace

PatchFrame patch_frame(const InletPatch3D& p) {
    PatchFrame f;
    f.n = unit_or_zero(p.normal);
    Vec3d a = p.axis - f.n * dot(p.axis, f.n);
    if (norm(a) < 1e-9) {
        int k = 0;  // the world axis most across the normal
        for (int j = 1; j < 3; ++j) if (std::fabs(f.n[j]) < std::fabs(f.n[k])) k = j;
        a = Vec3d::unit(k) - f.n * f.n[k];
    }
    f.e1 = unit_or_zero(a);
    f.e2 = cross(f.n, f.e1);
    return f;
}

double inlet_area(const InletPatch3D& p) {
    return p.shape == InletPatch3D::Shape::circle ? std::numbers::pi * p.radius * p.radius : p.width * p.height;
}

bool within_patch(const InletPatch3D& p, double s, double t, double inset) {
    if (p.shape == InletPatch3D::Shape::circle) return std::hypot(s, t) <= p.radius - inset;
    return std::fabs(s) <= 0.5 * p.width - inset && std::fabs(t) <= 0.5 * p.height - inset;
}

std::vector<Vec3d> inlet_lattice(const InletPatch3D& p, double dp) {
    const PatchFrame f = patch_frame(p);
    const bool circle = p.shape == InletPatch3D::Shape::circle;
    const int ns = int(std::floor((circle ? 2 * p.radius : p.width) / dp + 1e-9));
    const int nt = int(std::floor((circle ? 2 * p.radius : p.height) / dp + 1e-9));
    std::vector<Vec3d> out;
    const double slack = 1e-9 * dp;  // lattice points exactly dp/2 inside the rim stay
    for (int j = 0; j < nt; ++j)
        for (int i = 0; i < ns; ++i) {
            const double s = (i - 0.5 * (ns - 1)) * dp, t = (j - 0.5 * (nt - 1)) * dp;
            if (within_patch(p, s, t, 0.5 * dp - slack)) out.push_back(p.centre + f.e1 * s + f.e2 * t);
        }
    return out;
}

void check_inlet_patch(const SurfaceMesh& mesh, const InletPatch3D& patch, double dp, const std::string& file) {
    if (norm(patch.normal) == 0) throw InputError(file + ": the inlet normal is zero; give the direction of inflow");
    check_size(patch, dp, file);
    check_on_surface(mesh, patch, dp, file);
    check_direction(mesh, patch, dp, file);
}

}  // namespace sphcast
