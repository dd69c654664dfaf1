#include "sphcast/analysis/dam_break.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <span>
#include <string_view>
#include <utility>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

constexpr double shift_max = 0.4;
constexpr double shift_step = 0.001;

// Fluid particles near one position, found through a hashed grid of cells as wide as
// the search radius. Cells that collide in the hash only cost extra distance tests.
template <int D>
class CellHash {
public:
    using Cell = std::array<std::int64_t, D>;

    CellHash(const VectorRef<D>& x, const std::vector<std::uint32_t>& members, double cell_size)
        : x_(x), inv_size_(1 / cell_size) {
        entries_.reserve(members.size());
        for (std::uint32_t i : members) entries_.emplace_back(hash(cell_of(x[i])), i);
        std::sort(entries_.begin(), entries_.end());
    }

    // Number of members other than i within sqrt(radius2) of particle i, counting stops at limit.
    int count_near(std::uint32_t i, double radius2, int limit) const {
        const Vec<D> x = x_[i];
        int found = 0;
        for (std::uint64_t key : neighbour_keys(cell_of(x))) {
            auto range = std::equal_range(entries_.begin(), entries_.end(), std::pair{key, 0u},
                                          [](const auto& a, const auto& b) { return a.first < b.first; });
            for (auto e = range.first; e != range.second; ++e) {
                if (e->second == i) continue;
                double r2 = 0;
                for (int a = 0; a < D; ++a) {
                    const double d = double(x_.c[a][e->second]) - x[a];
                    r2 += d * d;
                }
                if (r2 <= radius2 && ++found >= limit) return found;
            }
        }
        return found;
    }

private:
    Cell cell_of(const Vec<D>& x) const {
        Cell c;
        for (int a = 0; a < D; ++a) c[a] = static_cast<std::int64_t>(std::floor(x[a] * inv_size_));
        return c;
    }

    static std::uint64_t hash(const Cell& c) {
        constexpr std::uint64_t mult[3] = {0x9E3779B97F4A7C15ull, 0xC2B2AE3D27D4EB4Full, 0x165667B19E3779F9ull};
        std::uint64_t h = 0;
        for (int a = 0; a < D; ++a) h = (h ^ static_cast<std::uint64_t>(c[a])) * mult[a];
        return h ^ (h >> 29);
    }

    // Keys of the 3^D cells around c, each once, so colliding cells are not scanned twice.
    static std::vector<std::uint64_t> neighbour_keys(const Cell& c) {
        std::vector<std::uint64_t> keys;
        int n = 1;
        for (int a = 0; a < D; ++a) n *= 3;
        for (int k = 0; k < n; ++k) {
            Cell q = c;
            for (int a = 0, r = k; a < D; ++a, r /= 3) q[a] += r % 3 - 1;
            keys.push_back(hash(q));
        }
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        return keys;
    }

    VectorRef<D> x_;
    double inv_size_;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> entries_;
};

template <int D>
bool finite_position(const Vec<D>& x) {
    for (int a = 0; a < D; ++a)
        if (!std::isfinite(x[a])) return false;
    return true;
}

// Linear interpolation in samples with strictly increasing T, for s.front().T <= T <= s.back().T.
double interpolate(const std::vector<FrontSample>& s, double T) {
    auto hi = std::upper_bound(s.begin(), s.end(), T, [](double t, const FrontSample& q) { return t < q.T; });
    if (hi == s.end()) return s.back().Z;
    if (hi == s.begin()) return s.front().Z;
    const auto lo = hi - 1;
    return lo->Z + (T - lo->T) / (hi->T - lo->T) * (hi->Z - lo->Z);
}

double fitted_speed(const std::vector<FrontSample>& s, double t_lo, double t_hi, const char* which) {
    std::vector<double> T, Z;
    for (const FrontSample& q : s)
        if (q.T >= t_lo && q.T <= t_hi) { T.push_back(q.T); Z.push_back(q.Z); }
    if (T.size() < 2)
        throw InputError(std::string("compare_front: fewer than 2 ") + which + " front samples with " +
                         std::to_string(t_lo) + " <= T <= " + std::to_string(t_hi));
    return fit_line(T, Z).slope;
}

struct RelativeError {
    double rms, max;
};

RelativeError relative_error(const std::vector<FrontSample>& sim, const std::vector<FrontSample>& rows, double dT) {
    double sum2 = 0, max = 0;
    for (const FrontSample& r : rows) {
        const double e = (interpolate(sim, r.T - dT) - r.Z) / r.Z;
        sum2 += e * e;
        max = std::max(max, std::abs(e));
    }
    return {std::sqrt(sum2 / rows.size()), max};
}

void check_increasing(const std::vector<FrontSample>& sim) {
    for (std::size_t i = 1; i < sim.size(); ++i)
        if (!(sim[i].T > sim[i - 1].T))
            throw InputError("compare_front: simulated front times must increase strictly (sample " +
                             std::to_string(i) + ")");
}

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool parse_double(std::string_view s, double& v) {
    s = trim(s);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(v);
}

// The front rule of dam_break_front over the first n positions of x.
template <int D>
double front_among(const VectorRef<D>& x, std::size_t n, double spacing, double floor_y, int up_axis) {
    if (!(spacing > 0)) throw InputError("dam_break_front: the particle spacing must be positive");
    if (up_axis <= 0 || up_axis >= D)
        throw InputError("dam_break_front: the vertical axis must be 1" + std::string(D == 3 ? " or 2" : "") +
                         ", the front moves along axis 0");
    const double radius = front_neighbour_radius * spacing;
    const double layer = front_layer_height * spacing;

    // Neighbours of layer particles can sit up to one radius outside the layer.
    std::vector<std::uint32_t> nearby, candidates;
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite_position(x[i])) continue;
        const double h = x.c[up_axis][i] - floor_y;
        if (h < -radius || h >= layer + radius) continue;
        nearby.push_back(static_cast<std::uint32_t>(i));
        if (h >= 0 && h < layer) candidates.push_back(static_cast<std::uint32_t>(i));
    }

    // Furthest first: the first candidate that is not spray is the front.
    std::sort(candidates.begin(), candidates.end(),
              [&](std::uint32_t a, std::uint32_t b) { return x.c[0][a] > x.c[0][b]; });
    const CellHash<D> grid(x, nearby, radius);
    for (std::uint32_t i : candidates)
        if (grid.count_near(i, radius * radius, front_min_neighbours) >= front_min_neighbours)
            return x.c[0][i];
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

template <int D>
double dam_break_front(const ParticleGroup& fluid, double spacing, double floor_y, int up_axis) {
    return front_among<D>(vector_field<D>(fluid, "position"), fluid.size(), spacing, floor_y, up_axis);
}

template <int D>
std::vector<double> dam_break_front_neighbourhood(const ParticleGroup& fluid, double spacing, double floor_y, double x_from,
                                                  int up_axis) {
    const double radius = front_neighbour_radius * spacing, layer = front_layer_height * spacing;
    const VectorRef<D> x = vector_field<D>(fluid, "position");
    std::vector<double> points;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const double h = x.c[up_axis][i] - floor_y;
        if (!finite_position(x[i]) || h < -radius || h >= layer + radius || x.c[0][i] < x_from - radius) continue;
        for (int a = 0; a < D; ++a) points.push_back(x.c[a][i]);
    }
    return points;
}

template <int D>
double dam_break_front_of(std::span<const double> points, double spacing, double floor_y, int up_axis) {
    const std::size_t n = points.size() / D;
    std::array<std::vector<float>, D> c;
    VectorRef<D> x;
    for (int a = 0; a < D; ++a) {
        c[a].resize(n);
        for (std::size_t i = 0; i < n; ++i) c[a][i] = float(points[i * D + a]);  // floats, as they were
        x.c[a] = c[a].data();
    }
    return front_among<D>(x, n, spacing, floor_y, up_axis);
}

template double dam_break_front<2>(const ParticleGroup&, double, double, int);
template double dam_break_front<3>(const ParticleGroup&, double, double, int);
template std::vector<double> dam_break_front_neighbourhood<2>(const ParticleGroup&, double, double, double, int);
template std::vector<double> dam_break_front_neighbourhood<3>(const ParticleGroup&, double, double, double, int);
template double dam_break_front_of<2>(std::span<const double>, double, double, int);
template double dam_break_front_of<3>(std::span<const double>, double, double, int);

FrontMetrics compare_front(const std::vector<FrontSample>& sim, const std::vector<FrontSample>& experiment,
                           double t_fit_lo, double t_fit_hi, double t_max) {
    check_increasing(sim);
    std::vector<FrontSample> rows;
    if (!sim.empty())
        for (const FrontSample& r : experiment)
            if (r.T > 0 && r.T <= t_max && r.T >= sim.front().T && r.T <= sim.back().T) rows.push_back(r);
    if (rows.empty()) throw InputError("compare_front: the simulation covers none of the experimental rows");

    FrontMetrics m{};
    m.points = static_cast<int>(rows.size());
    m.speed_exp = fitted_speed(experiment, t_fit_lo, t_fit_hi, "experimental");
    m.speed_sim = fitted_speed(sim, t_fit_lo, t_fit_hi, "simulated");
    m.speed_error = (m.speed_sim - m.speed_exp) / m.speed_exp;

    const RelativeError raw = relative_error(sim, rows, 0);
    m.raw_rms = raw.rms;
    m.raw_max = raw.max;

    // Z_sim(T - dT) must stay inside the simulated range for the earliest row.
    double earliest = rows.front().T;
    for (const FrontSample& r : rows) earliest = std::min(earliest, r.T);
    const double shift_limit = std::min(shift_max, earliest - sim.front().T);
    m.best_shift = 0;
    m.shifted_rms = raw.rms;
    for (int k = 1; k * shift_step <= shift_limit + 1e-12; ++k) {
        const double rms = relative_error(sim, rows, k * shift_step).rms;
        if (rms < m.shifted_rms) { m.shifted_rms = rms; m.best_shift = k * shift_step; }
    }
    return m;
}

std::vector<FrontSample> read_two_column_csv(const std::string& path, const std::string& first, const std::string& second) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the data file");
    std::string line;
    int line_no = 0;
    const std::string header_text = first + "," + second;
    const auto fail = [&](const std::string& why) {
        throw InputError(path + ":" + std::to_string(line_no) + ": " + why);
    };

    ++line_no;
    if (!std::getline(in, line)) fail("empty file, expected the header '" + header_text + "'");
    const std::string_view header = trim(line);
    const auto comma = header.find(',');
    if (comma == std::string_view::npos || trim(header.substr(0, comma)) != first ||
        trim(header.substr(comma + 1)) != second)
        fail("expected the header '" + header_text + "'");

    std::vector<FrontSample> rows;
    while (std::getline(in, line)) {
        ++line_no;
        const std::string_view text = trim(line);
        if (text.empty()) continue;
        const auto sep = text.find(',');
        FrontSample s{};
        if (sep == std::string_view::npos || !parse_double(text.substr(0, sep), s.T) ||
            !parse_double(text.substr(sep + 1), s.Z))
            fail("expected two numbers '" + header_text + "', got '" + std::string(text) + "'");
        if (!rows.empty() && !(s.T > rows.back().T)) fail(first + " must increase strictly");
        rows.push_back(s);
    }
    if (in.bad()) fail("read error");
    if (rows.empty()) fail("no data rows");
    return rows;
}

std::vector<FrontSample> read_front_csv(const std::string& path) { return read_two_column_csv(path, "T", "Z"); }

template <int D>
double dam_break_height(const ParticleGroup& fluid, double spacing, double back_x, double floor_y, int up_axis) {
    const VectorRef<D> x = vector_field<D>(fluid, "position");
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const double from_wall = x.c[0][i] - back_x;
        if (!finite_position(x[i]) || from_wall < -0.5 * spacing || from_wall >= 1.5 * spacing) continue;
        top = std::max(top, double(x.c[up_axis][i]));
    }
    return std::isfinite(top) ? top + 0.5 * spacing - floor_y : std::numeric_limits<double>::quiet_NaN();
}

template double dam_break_height<2>(const ParticleGroup&, double, double, double, int);
template double dam_break_height<3>(const ParticleGroup&, double, double, double, int);

HeightMetrics compare_height(const std::vector<FrontSample>& sim, const std::vector<FrontSample>& experiment) {
    check_increasing(sim);
    std::vector<FrontSample> rows;
    if (!sim.empty())
        for (const FrontSample& r : experiment)
            if (r.T >= sim.front().T && r.T <= sim.back().T) rows.push_back(r);
    if (rows.empty()) throw InputError("compare_height: the simulation covers none of the experimental rows");
    const RelativeError e = relative_error(sim, rows, 0);
    return {e.rms, e.max, int(rows.size())};
}

}  // namespace sphcast
