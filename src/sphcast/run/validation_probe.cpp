#include "sphcast/run/validation_probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "sphcast/analysis/dam_break.hpp"
#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/analysis/poiseuille.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/setup/box_setup.hpp"

namespace sphcast {
namespace {

// Three significant digits; rounded up, so that a time a message suggests suffices.
std::string three_digits(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}
std::string three_digits_up(double v) {
    const double unit = v > 0 ? std::pow(10.0, std::floor(std::log10(v)) - 2) : 1;
    return three_digits(v > 0 ? std::ceil(v / unit - 1e-9) * unit : v);
}

const WallBoxSpec& tank_of(const Case& c) {
    if (c.wall_boxes.empty())
        throw InputError(c.source_file + ": validation." + c.validation.type + " needs a wall box (geometry.wall_boxes)");
    return c.wall_boxes.front();
}

// Hydrostatic tank: pressure at the bottom against rho0 g H, averaged over every step of the
// last quarter of the run (the weakly compressible column rings acoustically), and the
// residual speed at the end.
template <int D>
class HydrostaticProbe : public ArchivedProbe<D, HydrostaticProbe<D>> {
public:
    explicit HydrostaticProbe(const Case& c) : c_(c), tank_(tank_of(c)), g_(c.gravity_magnitude()) {}

    void sample(double time, const Particles<D>& p, const AcrossProcesses<D>& across) override {
        if (time < c_.start_time + 0.75 * (c_.end_time - c_.start_time)) return;
        const double H = column_height(p, across);
        std::vector<double> band;  // (height above the floor, pressure) of the particles fitted
        const int up = D - 1;
        const VectorRef<D> x = vector_field<D>(p.fluid, "position");
        const float* pressure = p.fluid.scalar_data("pressure");
        for (std::size_t i = 0; i < p.fluid.size(); ++i) {
            const double h = x.c[up][i] - tank_.min[up];
            if (h > 0.1 * H && h < 0.7 * H) { band.push_back(h); band.push_back(pressure[i]); }
        }
        band = across.concatenated(std::move(band));
        std::vector<double> y, pr;
        for (std::size_t k = 0; k < band.size(); k += 2) { y.push_back(band[k]); pr.push_back(band[k + 1]); }
        const LineFit fit = fit_line(y, pr);
        // The fluid's lowest face lies half a spacing above the wall particles.
        bottom_.push_back(fit.intercept + fit.slope * 0.5 * c_.spacing);
        slope_.push_back(-fit.slope);
    }

    void finish(double, const Particles<D>& p, const AcrossProcesses<D>& across, std::map<std::string, double>& f) override {
        const double H = column_height(p, across);
        const double expected = c_.density * g_ * H, bottom = mean(bottom_), slope = mean(slope_);
        double vmax = 0;
        for (std::size_t i = 0; i < p.fluid.size(); ++i) vmax = std::max(vmax, double(norm(vector_at<D>(p.fluid, "velocity", i))));
        vmax = across.max(vmax);
        f["hydrostatic_height"] = H;
        f["hydrostatic_bottom_pressure"] = bottom;
        f["hydrostatic_expected_pressure"] = expected;
        f["hydrostatic_bottom_error"] = bottom / expected - 1;
        f["hydrostatic_gradient_error"] = slope / (c_.density * g_) - 1;
        f["hydrostatic_speed_ratio"] = vmax / std::sqrt(g_ * H);
        f["hydrostatic_samples"] = double(bottom_.size());
    }

    template <class A>
    void state(A& a) { a(bottom_); a(slope_); }

private:
    static double mean(const std::vector<double>& v) {
        if (v.empty()) throw RunError("hydrostatic validation: no samples in the last quarter of the run");
        double s = 0;
        for (double x : v) s += x;
        return s / double(v.size());
    }
    // The column's height from the melt's rest volume over every process (an exact sum).
    double column_height(const Particles<D>& p, const AcrossProcesses<D>& across) const {
        return sphcast::column_height<D>(across.sum(rest_volume(p.fluid, c_.density)), tank_, c_.spacing);
    }

    const Case& c_;
    const WallBoxSpec& tank_;
    double g_;
    std::vector<double> bottom_, slope_;
};

// Dam break: the front Z(T) against Martin & Moyce (front speed, shifted and raw RMS).
template <int D>
class DamBreakProbe : public ArchivedProbe<D, DamBreakProbe<D>> {
public:
    explicit DamBreakProbe(const Case& c)
        : c_(c), tank_(tank_of(c)), a_(c.validation.column_width), g_(c.gravity_magnitude()) {
        if (!(a_ > 0)) throw InputError(c.source_file + ": validation.column_width must be > 0 for a dam break");
        if (c.validation.data.empty()) throw InputError(c.source_file + ": validation.data (the T,Z front CSV) is required for a dam break");
        // A run that ends before the speed fit's window opens has no front speed to report:
        // refused before it runs, not after.
        if (!(g_ > 0)) throw InputError(c.source_file + ": key 'gravity': a dam break needs gravity; give it, e.g. [0, -9.81]");
        const double per_T = 1 / T_per_second_, ends_at = (c.end_time - c.start_time) * T_per_second_;
        if (!(ends_at > front_fit_from))
            throw InputError(c.source_file + ": key 'time.end': the dam break's front is compared with Martin & Moyce's over T = t sqrt(2 g / a) from " +
                             three_digits(front_fit_from) + " to " + three_digits(front_fit_to) + ", but the run ends at T = " +
                             three_digits(ends_at) + ". Set time.end to at least " + three_digits_up(c.start_time + front_fit_from * per_T) +
                             " s (the whole window: " + three_digits_up(c.start_time + front_fit_to * per_T) + " s), or validation.type: none.");
        experiment_ = read_front_csv(c.validation.data);
        if (!c.validation.height_data.empty()) height_experiment_ = read_two_column_csv(c.validation.height_data, "tau", "H");
    }

    void sample(double time, const Particles<D>& p, const AcrossProcesses<D>& across) override {
        const double T = (time - c_.start_time) * T_per_second_;
        if (!height_experiment_.empty() && (height_.empty() || T / std::sqrt(2.0) > height_.back().T)) {
            const double h = highest(across, dam_break_height<D>(p.fluid, c_.spacing, tank_.min[0], tank_.min[D - 1], D - 1));
            if (std::isfinite(h)) height_.push_back({T / std::sqrt(2.0), h / (2 * a_)});  // tau = t sqrt(g / a), H = h / 2a
        }
        const double z = front(p, across);
        if (!std::isfinite(z)) return;
        if (!front_.empty() && T <= front_.back().T) return;
        // The front is a particle centre; the fluid's edge lies half a spacing further on.
        front_.push_back({T, (z + 0.5 * c_.spacing - tank_.min[0]) / a_});
    }

    void finish(double, const Particles<D>&, const AcrossProcesses<D>&, std::map<std::string, double>& f) override {
        const FrontMetrics m = compare_front(front_, experiment_);
        f["dam_break_speed_sim"] = m.speed_sim;
        f["dam_break_speed_exp"] = m.speed_exp;
        f["dam_break_speed_error"] = m.speed_error;
        f["dam_break_raw_rms"] = m.raw_rms;
        f["dam_break_raw_max"] = m.raw_max;
        f["dam_break_best_shift"] = m.best_shift;
        f["dam_break_shifted_rms"] = m.shifted_rms;
        f["dam_break_points"] = m.points;
        if (height_experiment_.empty()) return;
        const HeightMetrics h = compare_height(height_, height_experiment_);
        f["dam_break_height_rms"] = h.rms;
        f["dam_break_height_max"] = h.max;
        f["dam_break_height_points"] = h.points;
    }

    template <class A>
    void state(A& a) { a(front_); a(height_); }

private:
    // The largest over the processes, where NaN (no particle there) is below any value.
    static double highest(const AcrossProcesses<D>& across, double v) {
        constexpr double none = -std::numeric_limits<double>::infinity();
        const double m = across.max(std::isnan(v) ? none : v);
        return m == none ? std::numeric_limits<double>::quiet_NaN() : m;
    }

    // Over several processes: each one's own front bounds the whole melt's from below, and
    // only the particles near and beyond that bound travel (analysis/dam_break.hpp).
    double front(const Particles<D>& p, const AcrossProcesses<D>& across) const {
        const double floor = tank_.min[D - 1];
        const double mine = dam_break_front<D>(p.fluid, c_.spacing, floor, D - 1);
        if (!across.distributed()) return mine;
        const double from = across.max(std::isnan(mine) ? -std::numeric_limits<double>::infinity() : mine);
        const std::vector<double> near = across.concatenated(dam_break_front_neighbourhood<D>(p.fluid, c_.spacing, floor, from, D - 1));
        return dam_break_front_of<D>(near, c_.spacing, floor, D - 1);
    }

    const Case& c_;
    const WallBoxSpec& tank_;
    double a_, g_;
    double T_per_second_ = std::sqrt(2 * g_ / a_);  // Martin & Moyce's T = t sqrt(2 g / a)
    std::vector<FrontSample> experiment_, front_;
    std::vector<FrontSample> height_experiment_, height_;  // (tau, H)
};

// Plane Poiseuille flow: velocity profile u(y) against the start-up series, L2 relative to the peak.
template <int D>
class PoiseuilleProbe : public ArchivedProbe<D, PoiseuilleProbe<D>> {
public:
    explicit PoiseuilleProbe(const Case& c) : c_(c), tank_(tank_of(c)), L_(c.validation.gap) {
        if (!(L_ > 0)) throw InputError(c.source_file + ": validation.gap must be > 0 for Poiseuille flow");
    }

    void sample(double time, const Particles<D>& p, const AcrossProcesses<D>& across) override {
        const double t = time - c_.start_time;
        // The series solution is costly: compare a hundred times over the run.
        if (t <= 0 || t < next_) return;
        next_ = t + 0.01 * (c_.end_time - c_.start_time);
        const double e = error_at(t, p, across), tau = c_.kinematic_viscosity() * t / (L_ * L_);
        // The early transient (nu t / L^2 < 0.01) is resolved by few particles; judge it from there on.
        if (tau >= 0.01) transient_max_ = std::max(transient_max_, e);
        for (std::size_t k = 0; k < std::size(milestones_); ++k)
            if (tau >= milestones_[k] && at_milestone_[k] < 0) at_milestone_[k] = e;
    }

    void finish(double time, const Particles<D>& p, const AcrossProcesses<D>& across, std::map<std::string, double>& f) override {
        const double t = time - c_.start_time;
        f["poiseuille_l2_final"] = error_at(t, p, across);
        f["poiseuille_l2_transient_max"] = transient_max_;
        for (std::size_t k = 0; k < std::size(milestones_); ++k)
            if (at_milestone_[k] >= 0) f["poiseuille_l2_at_" + format_tau(milestones_[k])] = at_milestone_[k];
        f["poiseuille_peak_exact"] = poiseuille_peak(L_, c_.kinematic_viscosity(), c_.gravity[0]);
        f["poiseuille_diffusion_time"] = c_.kinematic_viscosity() * t / (L_ * L_);
    }

    template <class A>
    void state(A& a) {
        a(next_);
        a(transient_max_);
        for (double& e : at_milestone_) a(e);
    }

private:
    double error_at(double t, const Particles<D>& p, const AcrossProcesses<D>& across) const {
        std::vector<double> profile;  // (height above the wall, velocity along the flow) of each particle
        for (std::size_t i = 0; i < p.fluid.size(); ++i) {
            profile.push_back(vector_at<D>(p.fluid, "position", i)[1] - tank_.min[1]);
            profile.push_back(vector_at<D>(p.fluid, "velocity", i)[0]);
        }
        profile = across.concatenated(std::move(profile));
        std::vector<double> y, u;
        for (std::size_t k = 0; k < profile.size(); k += 2) { y.push_back(profile[k]); u.push_back(profile[k + 1]); }
        return profile_l2_error(y, u, t, L_, c_.kinematic_viscosity(), c_.gravity[0]);
    }

    const Case& c_;
    const WallBoxSpec& tank_;
    double L_;
    double next_ = 0;
    // The profile error reported near these nu t / L^2.
    static constexpr double milestones_[] = {0.01, 0.05, 0.1, 0.5};
    double at_milestone_[4] = {-1, -1, -1, -1};
    static std::string format_tau(double tau) {
        std::string s = std::to_string(tau);
        return s.substr(0, s.find_last_not_of('0') + 1);
    }
    double transient_max_ = 0;
};

}  // namespace

template <int D>
std::unique_ptr<ValidationProbe<D>> make_validation_probe(const Case& c) {
    const std::string& t = c.validation.type;
    if (t == "hydrostatic") return std::make_unique<HydrostaticProbe<D>>(c);
    if (t == "dam_break") return std::make_unique<DamBreakProbe<D>>(c);
    if (t == "poiseuille") return std::make_unique<PoiseuilleProbe<D>>(c);
    return nullptr;
}

template <int D>
std::size_t particles_outside_walls(const Case& c, const Particles<D>& p) {
    if (c.wall_boxes.empty()) return 0;
    const WallBoxSpec& box = c.wall_boxes.front();
    std::size_t n = 0;
    const VectorRef<D> pos = vector_field<D>(p.fluid, "position");
    for (std::size_t i = 0; i < p.fluid.size(); ++i) {
        bool out = false;
        for (int a = 0; a < D; ++a) {
            if (c.periodic[a]) continue;
            const double x = pos.c[a][i];
            out = out || (x <= box.min[a] && !face_open(box, a, -1)) || (x >= box.max[a] && !face_open(box, a, +1));
        }
        n += out;
    }
    return n;
}

template std::unique_ptr<ValidationProbe<2>> make_validation_probe<2>(const Case&);
template std::unique_ptr<ValidationProbe<3>> make_validation_probe<3>(const Case&);
template std::size_t particles_outside_walls<2>(const Case&, const Particles<2>&);
template std::size_t particles_outside_walls<3>(const Case&, const Particles<3>&);

}  // namespace sphcast
