#pragma once
// Memory of this process, for run summaries, the memory-per-particle budget and the soak test.
#include <cstddef>

namespace sphcast {

// Peak resident set size (VmHWM in /proc/self/status) in bytes; 0 where unavailable.
std::size_t peak_resident_bytes();

// Resident set size now (VmRSS) in bytes; 0 where unavailable.
std::size_t resident_bytes();

// Starts the peak (VmHWM) over from the resident set now (Linux: /proc/self/clear_refs), so a
// benchmark can measure its own peak; false where the kernel does not allow it.
bool reset_peak_resident();

}  // namespace sphcast
