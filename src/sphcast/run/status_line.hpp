#pragma once
// The live status line of a run: simulated time, fill, step rate, particles and an ETA.
#include <cstddef>
#include <string>

#include "sphcast/case/case.hpp"

namespace sphcast {

// fill < 0: the case has no fill monitor. The ETA comes from the fill rate when the run stops
// at a fill fraction, else from the rate of simulated time.
std::string status_line(const Case& c, double time, double fill, double wall_seconds, std::size_t steps,
                        std::size_t particles);

}  // namespace sphcast
