#pragma once
// When a run writes checkpoints: every so many simulated seconds ("0.01") or wall-clock
// seconds ("30s", "10min", "2h"); never by default.
#include <chrono>
#include <string>

namespace sphcast {

struct CheckpointEvery {
    double simulated = 0;  // seconds of simulated time, 0: not by simulated time
    double wall = 0;       // seconds of wall-clock time, 0: not by wall-clock time
    bool any() const { return simulated > 0 || wall > 0; }
};

// Throws InputError for anything but a positive number with an optional s/min/h suffix.
CheckpointEvery parse_checkpoint_every(const std::string& text);

class CheckpointClock {
public:
    CheckpointClock(CheckpointEvery every, double sim_time);
    // Whether a checkpoint is due at sim_time; if so, the clock starts its next interval.
    bool due(double sim_time);

private:
    CheckpointEvery every_;
    double next_sim_;
    std::chrono::steady_clock::time_point last_wall_;
};

}  // namespace sphcast
