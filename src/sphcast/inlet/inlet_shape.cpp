#include "sphcast/inlet/inlet_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sphcast {
namespace {

template <int D>
Vec<D, double> unit(Vec<D, double> v) {
    return v * (1.0 / norm(v));
}

// Two unit vectors spanning the plane normal to n, the first along `hint` projected.
std::array<Vec<3, double>, 2> plane_axes(const Vec<3, double>& n, Vec<3, double> hint) {
    hint -= n * dot(hint, n);
    if (norm(hint) < 1e-9) {  // no usable hint: take the axis least aligned with n
        int a = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(n[k]) < std::abs(n[a])) a = k;
        hint = Vec<3, double>::unit(a);
        hint -= n * dot(hint, n);
    }
    const Vec<3, double> e1 = unit(hint);
    const Vec<3, double> e2{{n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]}};
    return {e1, e2};
}

int count_across(double length, double dp) { return std::max(1, int(std::lround(length / dp))); }

// Position k of n equal shares of [-length/2, length/2], at the middle of its share.
double share_centre(int k, int n, double length) { return (k + 0.5) * length / n - 0.5 * length; }

}  // namespace

InletShape<2> segment_inlet(const Vec<2, double>& centre, const Vec<2, double>& normal, double width, double dp) {
    InletShape<2> s{centre, unit(normal), {}, width, dp};
    const Vec<2, double> t{{-s.normal[1], s.normal[0]}};
    const int n = count_across(width, dp);
    for (int k = 0; k < n; ++k) s.offsets.push_back(t * share_centre(k, n, width));
    return s;
}

InletShape<3> rectangle_inlet(const Vec<3, double>& centre, const Vec<3, double>& normal, const Vec<3, double>& width_axis,
                              double width, double height, double dp) {
    InletShape<3> s{centre, unit(normal), {}, width * height, dp};
    const auto [e1, e2] = plane_axes(s.normal, width_axis);
    const int nw = count_across(width, dp), nh = count_across(height, dp);
    for (int j = 0; j < nh; ++j)
        for (int i = 0; i < nw; ++i)
            s.offsets.push_back(e1 * share_centre(i, nw, width) + e2 * share_centre(j, nh, height));
    return s;
}

InletShape<3> circle_inlet(const Vec<3, double>& centre, const Vec<3, double>& normal, double radius, double dp) {
    const double area = std::numbers::pi * radius * radius;
    InletShape<3> best{centre, unit(normal), {}, area, dp};
    const double rim = std::max(0.0, radius - 0.25 * dp);
    const auto [e1, e2] = plane_axes(best.normal, Vec<3, double>{});
    const int reach = int(std::ceil(radius / dp)) + 1;
    double best_error = 1e300;
    for (double shift : {0.0, 0.5}) {
        std::vector<Vec<3, double>> points;
        for (int j = -reach; j <= reach; ++j)
            for (int i = -reach; i <= reach; ++i) {
                const double a = (i + shift) * dp, b = (j + shift) * dp;
                if (a * a + b * b <= rim * rim) points.push_back(e1 * a + e2 * b);
            }
        const double error = std::abs(double(points.size()) * dp * dp - area);
        if (!points.empty() && error < best_error) { best_error = error; best.offsets = std::move(points); }
    }
    if (best.offsets.empty()) best.offsets.push_back(Vec<3, double>{});
    best.row_spacing = double(best.offsets.size()) * dp * dp * dp / area;
    return best;
}

}  // namespace sphcast
