#pragma once
// Peak memory of this process, for run summaries and the memory-per-particle budget.
#include <cstddef>

namespace sphcast {

// Peak resident set size (VmHWM in /proc/self/status) in bytes; 0 where unavailable.
std::size_t peak_resident_bytes();

}  // namespace sphcast
