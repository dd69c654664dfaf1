#include "sphcast/run/checkpoint_schedule.hpp"

#include <cmath>
#include <cstdlib>

#include "sphcast/core/error.hpp"

namespace sphcast {

CheckpointEvery parse_checkpoint_every(const std::string& text) {
    const char* begin = text.c_str();
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    const std::string suffix(end);
    const bool number = end != begin && std::isfinite(value) && value > 0;
    CheckpointEvery e;
    if (number && suffix.empty()) e.simulated = value;
    else if (number && suffix == "s") e.wall = value;
    else if (number && suffix == "min") e.wall = 60 * value;
    else if (number && suffix == "h") e.wall = 3600 * value;
    else
        throw InputError("--checkpoint-every needs a positive number of simulated seconds (e.g. 0.01) or wall-clock "
                         "time with s, min or h (e.g. 30s, 10min); got '" + text + "'");
    return e;
}

CheckpointClock::CheckpointClock(CheckpointEvery every, double sim_time)
    : every_(every), next_sim_(sim_time + every.simulated), last_wall_(std::chrono::steady_clock::now()) {}

bool CheckpointClock::due(double sim_time) {
    const auto now = std::chrono::steady_clock::now();
    const bool by_sim = every_.simulated > 0 && sim_time >= next_sim_ * (1 - 1e-12);
    const bool by_wall = every_.wall > 0 && std::chrono::duration<double>(now - last_wall_).count() >= every_.wall;
    if (!by_sim && !by_wall) return false;
    if (every_.simulated > 0)
        while (next_sim_ <= sim_time * (1 + 1e-12)) next_sim_ += every_.simulated;
    last_wall_ = now;
    return true;
}

}  // namespace sphcast
