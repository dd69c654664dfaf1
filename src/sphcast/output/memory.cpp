#include "sphcast/output/memory.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace sphcast {

std::size_t peak_resident_bytes() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmHWM:", 0) != 0) continue;
        std::istringstream fields(line.substr(6));
        std::size_t kib = 0;
        std::string unit;
        // The kernel always reports this line in kB.
        if (fields >> kib >> unit && unit == "kB") return kib * 1024;
        return 0;
    }
    return 0;
}

}  // namespace sphcast
