#include "sphcast/output/memory.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace sphcast {
namespace {

// The value of a "Name:  N kB" line of /proc/self/status in bytes; 0 where it is missing.
std::size_t status_bytes(const std::string& name) {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind(name, 0) != 0) continue;
        std::istringstream fields(line.substr(name.size()));
        std::size_t kib = 0;
        std::string unit;
        // The kernel always reports these lines in kB.
        if (fields >> kib >> unit && unit == "kB") return kib * 1024;
        return 0;
    }
    return 0;
}

}  // namespace

std::size_t peak_resident_bytes() { return status_bytes("VmHWM:"); }

std::size_t resident_bytes() { return status_bytes("VmRSS:"); }

bool reset_peak_resident() {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    clear.flush();
    return bool(clear);
}

}  // namespace sphcast
