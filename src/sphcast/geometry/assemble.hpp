#pragma once
// From chained loops and paths plus the inlet segment to an oriented Outline2D, with the
// checks that make it a valid cavity boundary. Units are the drawing's; errors (InputError)
// quote coordinates in them and leave the file name to the caller.
#include <optional>

#include "sphcast/geometry/chain.hpp"
#include "sphcast/geometry/outline.hpp"

namespace sphcast {

struct InletSegment {
    Vec2d a, b;  // either order
};

// The inlet either closes an open wall path whose two ends are its ends, or replaces the
// straight stretch between its ends on a closed loop (ends on vertices or edges within tol).
// Throws for an inlet off the outline, walls left open, and crossing or touching loops.
Outline2D assemble_outline(Chains chains, const std::optional<InletSegment>& inlet, double tol);

}  // namespace sphcast
