#include "sphcast/setup/memory_check.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sphcast/core/error.hpp"

namespace sphcast {

ParticleEstimate estimate_particles(int dimension, double measure, double boundary, double dp, int wall_rows, ParticleBytes per) {
    ParticleEstimate e;
    e.per = per;
    e.fluid = measure / std::pow(dp, dimension);
    e.wall = boundary * wall_rows / std::pow(dp, dimension - 1);
    return e;
}

std::size_t available_memory_bytes() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::size_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return 0;
}

void check_fits_in_memory(const ParticleEstimate& e, double dp, int dimension, const std::string& file, const std::string& what) {
    const std::size_t available = available_memory_bytes();
    if (available == 0 || e.bytes() <= double(available)) return;
    // Particle counts scale as dp^-D (fluid) and dp^-(D-1) (walls): the fluid dominates.
    const double fit = dp * std::pow(e.bytes() / (0.8 * double(available)), 1.0 / dimension);
    char text[512];
    std::snprintf(text, sizeof text,
                  "%s: at particles.spacing = %g m %s needs about %.3g particles (%.3g fluid%s, %.3g wall), "
                  "about %.1f GiB, but this machine has %.1f GiB available; raise particles.spacing to %.2g m or more",
                  file.c_str(), dp, what.c_str(), e.fluid + e.wall, e.fluid, what == "the die" ? " when full" : "", e.wall,
                  e.bytes() / 1073741824.0,
                  double(available) / 1073741824.0, fit);
    throw InputError(text);
}

}  // namespace sphcast
