#include "sphcast/inlet/shot_profile.hpp"

#include <algorithm>
#include <stdexcept>

namespace sphcast {

ShotProfile ShotProfile::constant(double gate_velocity) {
    return table({0.0}, {gate_velocity});
}

ShotProfile ShotProfile::table(std::vector<double> times, std::vector<double> velocities, double velocity_scale) {
    if (times.empty() || times.size() != velocities.size())
        throw std::logic_error("ShotProfile: times and velocities must be non-empty and of equal length");
    ShotProfile s;
    s.times_ = std::move(times);
    s.velocities_ = std::move(velocities);
    for (double& v : s.velocities_) v *= velocity_scale;
    return s;
}

double ShotProfile::gate_velocity(double t) const {
    if (t <= times_.front()) return velocities_.front();
    if (t >= times_.back()) return velocities_.back();
    const auto k = std::size_t(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    const double w = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
    return velocities_[k - 1] + w * (velocities_[k] - velocities_[k - 1]);
}

double ShotProfile::integral_to(double t) const {
    if (t <= times_.front()) return velocities_.front() * (t - times_.front());
    double s = 0;
    for (std::size_t k = 1; k < times_.size() && times_[k - 1] < t; ++k) {
        const double t1 = std::min(t, times_[k]);
        s += 0.5 * (velocities_[k - 1] + gate_velocity(t1)) * (t1 - times_[k - 1]);  // trapezoid: exact for linear
    }
    if (t > times_.back()) s += velocities_.back() * (t - times_.back());
    return s;
}

double ShotProfile::displacement(double t0, double t1) const { return integral_to(t1) - integral_to(t0); }

double ShotProfile::max_gate_velocity() const {
    return *std::max_element(velocities_.begin(), velocities_.end());
}

}  // namespace sphcast
