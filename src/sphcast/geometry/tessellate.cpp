#include "sphcast/geometry/tessellate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

constexpr double pi = std::numbers::pi;

// A die wall needs hundreds of points per curve; this many means a coordinate or unit
// error (an arc of radius 1e12), which would otherwise cost minutes and gigabytes.
constexpr std::size_t max_curve_points = 100000;

[[noreturn]] void throw_too_many_points(const std::string& curve, double tol) {
    throw InputError(curve + " needs more than " + std::to_string(max_curve_points) +
                     " points to stay within the chord tolerance (" + std::to_string(tol) +
                     " drawing units); check its size and the drawing units");
}

// Largest angle step whose chord stays within tol of a circle of radius r; at most pi/4 so
// that even a coarse tolerance keeps a circle recognisably round.
double arc_step(double radius, double tol) {
    if (tol >= radius) return pi / 4;
    return std::min(pi / 4, 2 * std::acos(1 - tol / radius));
}

double chord_distance(const Vec2d& x, const Vec2d& a, const Vec2d& b) {
    return norm(x - closest_on_segment(x, a, b));
}

// Appends points of curve(t) on (t0, t1], halving until the curve at the mid and quarter
// parameters is within tol of the chord (three probes catch an S-bend inside one chord).
template <typename Curve>
void refine(const Curve& curve, double t0, const Vec2d& p0, double t1, const Vec2d& p1, double tol,
            int depth, std::vector<Vec2d>& out) {
    const double tm = 0.5 * (t0 + t1);
    const Vec2d pm = curve(tm);
    const double dev = std::max({chord_distance(pm, p0, p1), chord_distance(curve(0.5 * (t0 + tm)), p0, p1),
                                 chord_distance(curve(0.5 * (tm + t1)), p0, p1)});
    if ((dev <= tol && depth >= 2) || depth >= 30) {
        if (out.size() >= max_curve_points) throw_too_many_points("the curve", tol);
        out.push_back(p1);
        return;
    }
    refine(curve, t0, p0, tm, pm, tol, depth + 1, out);
    refine(curve, tm, pm, t1, p1, tol, depth + 1, out);
}

// The curve over the breakpoints (knots, fit parameters), each interval refined on its own.
template <typename Curve>
std::vector<Vec2d> tessellate(const Curve& curve, const std::vector<double>& breaks, double tol) {
    std::vector<Vec2d> out{curve(breaks.front())};
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
        if (breaks[i + 1] > breaks[i]) refine(curve, breaks[i], out.back(), breaks[i + 1], curve(breaks[i + 1]), tol, 0, out);
    return out;
}

void check_nurbs(const SplineDef& s) {
    const std::size_t n = s.control.size();
    const std::size_t p = std::size_t(std::max(s.degree, 0));
    if (s.degree < 1)
        throw InputError("SPLINE has degree " + std::to_string(s.degree) + "; the degree must be at least 1");
    if (n < p + 1)
        throw InputError("SPLINE of degree " + std::to_string(p) + " has " + std::to_string(n) +
                         " control points; it needs at least " + std::to_string(p + 1));
    if (s.knots.size() != n + p + 1)
        throw InputError("SPLINE has " + std::to_string(s.knots.size()) + " knots for " + std::to_string(n) +
                         " control points of degree " + std::to_string(p) + "; it needs " + std::to_string(n + p + 1) +
                         " (re-save the spline from the CAD program)");
    if (!std::is_sorted(s.knots.begin(), s.knots.end()) || !(s.knots[n] > s.knots[p]))
        throw InputError("SPLINE knots are not increasing; re-save the spline from the CAD program");
    if (!s.weights.empty() && s.weights.size() != n)
        throw InputError("SPLINE has " + std::to_string(s.weights.size()) + " weights for " + std::to_string(n) +
                         " control points");
    for (double w : s.weights)
        if (!(w > 0)) throw InputError("SPLINE has a weight " + std::to_string(w) + "; weights must be positive");
}

// de Boor's algorithm in homogeneous coordinates (x w, y w, w), so rational splines are exact.
Vec2d nurbs_at(const SplineDef& s, double u) {
    const int p = s.degree;
    const int n = int(s.control.size());
    const auto& U = s.knots;
    const auto last = U.begin() + n;
    int k = int(std::upper_bound(U.begin() + p, last, u) - U.begin()) - 1;
    k = std::clamp(k, p, n - 1);
    std::vector<std::array<double, 3>> d(p + 1);
    for (int j = 0; j <= p; ++j) {
        const int i = k - p + j;
        const double w = s.weights.empty() ? 1.0 : s.weights[i];
        d[j] = {s.control[i][0] * w, s.control[i][1] * w, w};
    }
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const int i = k - p + j;
            const double den = U[i + p - r + 1] - U[i];
            const double a = den > 0 ? (u - U[i]) / den : 0.0;
            for (int c = 0; c < 3; ++c) d[j][c] = (1 - a) * d[j - 1][c] + a * d[j][c];
        }
    return Vec2d{{d[p][0] / d[p][2], d[p][1] / d[p][2]}};
}

std::vector<Vec2d> nurbs_points(const SplineDef& s, double tol) {
    check_nurbs(s);
    const std::size_t n = s.control.size();
    std::vector<double> breaks(s.knots.begin() + s.degree, s.knots.begin() + n + 1);
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    return tessellate([&](double u) { return nurbs_at(s, u); }, breaks, tol);
}

// Second derivatives of the cubic spline through (t_i, y_i): natural ends (zero curvature),
// or a prescribed end slope where given. Tridiagonal, solved by the Thomas algorithm.
std::vector<double> cubic_moments(const std::vector<double>& t, const std::vector<double>& y,
                                  const std::optional<double>& slope0, const std::optional<double>& slope1) {
    const std::size_t n = t.size();
    std::vector<double> lo(n, 0), di(n, 1), up(n, 0), rhs(n, 0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
        lo[i] = h0;
        di[i] = 2 * (h0 + h1);
        up[i] = h1;
        rhs[i] = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    }
    if (slope0) {
        const double h = t[1] - t[0];
        di[0] = 2 * h;
        up[0] = h;
        rhs[0] = 6 * ((y[1] - y[0]) / h - *slope0);
    }
    if (slope1) {
        const double h = t[n - 1] - t[n - 2];
        lo[n - 1] = h;
        di[n - 1] = 2 * h;
        rhs[n - 1] = 6 * (*slope1 - (y[n - 1] - y[n - 2]) / h);
    }
    for (std::size_t i = 1; i < n; ++i) {
        const double m = lo[i] / di[i - 1];
        di[i] -= m * up[i - 1];
        rhs[i] -= m * rhs[i - 1];
    }
    std::vector<double> M(n);
    M[n - 1] = rhs[n - 1] / di[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) M[i] = (rhs[i] - up[i] * M[i + 1]) / di[i];
    return M;
}

std::optional<double> component(const std::optional<Vec2d>& v, int k) {
    if (!v) return std::nullopt;
    const double n = norm(*v);
    if (n == 0) return std::nullopt;
    return (*v)[k] / n;  // unit tangent: the chord-length parameter runs at about unit speed
}

// Cubic interpolation through the fit points, parametrised by chord length.
std::vector<Vec2d> fit_points(const SplineDef& s, double tol) {
    std::vector<Vec2d> f = s.fit;
    if (s.closed && norm(f.front() - f.back()) > 0) f.push_back(f.front());
    std::vector<double> t{0};
    std::vector<Vec2d> q{f.front()};
    for (std::size_t i = 1; i < f.size(); ++i) {
        const double h = norm(f[i] - q.back());
        if (h == 0) continue;  // repeated fit point
        t.push_back(t.back() + h);
        q.push_back(f[i]);
    }
    if (q.size() < 2) throw InputError("SPLINE has fewer than two distinct fit points and no control points");
    std::array<std::vector<double>, 2> y, M;
    for (int k = 0; k < 2; ++k) {
        for (const Vec2d& p : q) y[k].push_back(p[k]);
        M[k] = cubic_moments(t, y[k], component(s.start_tangent, k), component(s.end_tangent, k));
    }
    auto curve = [&](double u) {
        const std::size_t i = std::min<std::size_t>(std::upper_bound(t.begin(), t.end(), u) - t.begin(), t.size() - 1) - 1;
        const double h = t[i + 1] - t[i], a = t[i + 1] - u, b = u - t[i];
        Vec2d p;
        for (int k = 0; k < 2; ++k)
            p[k] = M[k][i] * a * a * a / (6 * h) + M[k][i + 1] * b * b * b / (6 * h) +
                   (y[k][i] / h - M[k][i] * h / 6) * a + (y[k][i + 1] / h - M[k][i + 1] * h / 6) * b;
        return p;
    };
    return tessellate(curve, t, tol);
}

}  // namespace

std::vector<Vec2d> arc_points(const Vec2d& centre, double radius, double a0, double sweep, double tol) {
    // In double first: a huge radius makes the step 0 and the count infinite.
    const double steps = std::ceil(std::abs(sweep) / arc_step(radius, tol));
    if (!(steps <= double(max_curve_points))) throw_too_many_points("an arc of radius " + std::to_string(radius), tol);
    const int n = std::max(1, int(steps));
    std::vector<Vec2d> out;
    out.reserve(n + 1);
    for (int i = 0; i <= n; ++i) {
        const double a = a0 + sweep * i / n;
        out.push_back(centre + Vec2d{{radius * std::cos(a), radius * std::sin(a)}});
    }
    return out;
}

std::vector<Vec2d> ellipse_points(const Vec2d& centre, const Vec2d& major, double ratio, double t0, double t1,
                                  double tol) {
    // The sweep within one turn, as for arcs: adding turns to t1 until it passes t0 never
    // ends for a huge t0.
    double sweep = std::fmod(t1 - t0, 2 * pi);
    if (sweep <= 0) sweep += 2 * pi;
    if (!std::isfinite(sweep)) throw InputError("ELLIPSE start and end parameters are not finite numbers");
    const Vec2d minor = left_normal(major) * ratio;
    auto curve = [&](double t) { return centre + major * std::cos(t) + minor * std::sin(t); };
    // Quarter-turn breakpoints keep every refined interval free of a full half-period;
    // counted rather than stepped, as t0 + pi / 2 is t0 itself for a huge t0.
    const int quarters = int(std::ceil(sweep / (pi / 2)));
    std::vector<double> breaks{t0};
    for (int i = 1; i < quarters; ++i) breaks.push_back(t0 + sweep * i / quarters);
    breaks.push_back(t0 + sweep);
    return tessellate(curve, breaks, tol);
}

std::vector<Vec2d> bulge_polyline(const std::vector<Vec2d>& v, const std::vector<double>& bulge, bool closed,
                                  double tol) {
    std::vector<Vec2d> out;
    const std::size_t n = v.size();
    const std::size_t edges = closed ? n : (n == 0 ? 0 : n - 1);
    for (std::size_t i = 0; i < edges; ++i) {
        const Vec2d& p = v[i];
        const Vec2d& q = v[(i + 1) % n];
        out.push_back(p);
        const double b = i < bulge.size() ? bulge[i] : 0.0;
        const double c = norm(q - p);
        if (std::abs(b) < 1e-12 || c == 0) continue;
        // Included angle 4 atan(b); the centre sits off the chord's midpoint along its left
        // normal by c / (2 tan(angle / 2)), which is negative (right) for clockwise arcs.
        const double angle = 4 * std::atan(b);
        const Vec2d dir = (q - p) * (1 / c);
        const Vec2d centre = (p + q) * 0.5 + left_normal(dir) * (c / (2 * std::tan(angle / 2)));
        const Vec2d r0 = p - centre;
        const auto arc = arc_points(centre, norm(r0), std::atan2(r0[1], r0[0]), angle, tol);
        out.insert(out.end(), arc.begin() + 1, arc.end() - 1);  // exact vertices, not recomputed ones
    }
    if (!closed && n > 0) out.push_back(v.back());
    return out;
}

std::vector<Vec2d> spline_points(const SplineDef& s, double tol) {
    if (!s.control.empty()) return nurbs_points(s, tol);
    if (!s.fit.empty()) return fit_points(s, tol);
    throw InputError("SPLINE has neither control points nor fit points");
}

}  // namespace sphcast
