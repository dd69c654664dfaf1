#pragma once
// dxflib allocates (and zero-fills) whatever an LWPOLYLINE (90), SPLINE (72, 73, 74) or
// LEADER (76) count announces: a damaged count throws std::bad_alloc out of it or takes
// gigabytes. The DXF reader runs this check on the file's text first, reading the groups
// exactly as dxflib does so that both see the same codes.
#include <string>

namespace sphcast {

// Throws InputError "line N: ..." (the caller adds the file name).
void check_dxflib_can_read(const std::string& text);

}  // namespace sphcast
