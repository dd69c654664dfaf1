#include "sphcast/run/status_line.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace sphcast {

std::string status_line(const Case& c, double time, double fill, double wall, std::size_t steps, std::size_t particles) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << "t = " << 1e3 * time << " ms of " << 1e3 * c.end_time << " ms";
    double progress = (time - c.start_time) / (c.end_time - c.start_time);
    if (fill >= 0) {
        s << ", fill " << std::setprecision(1) << 100 * fill << " %";
        if (c.fill.stop_fraction > 0) progress = std::max(progress, fill / c.fill.stop_fraction);
    }
    s << std::setprecision(0) << ", " << double(steps) / std::max(wall, 1e-9) << " steps/s, " << particles << " particles";
    if (progress > 0.001 && wall > 1) {
        const double left = wall * (1 - progress) / progress;
        s << ", ETA " << int(left / 60) << " min " << int(left) % 60 << " s";
    }
    return s.str();
}

}  // namespace sphcast
