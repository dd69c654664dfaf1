#pragma once
// Finds where closed loops cross or touch themselves or each other.
#include <cstddef>
#include <optional>
#include <vector>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

struct Crossing {
    Vec2d at;
    std::size_t loop_a = 0, loop_b = 0;  // equal: the loop crosses itself
};

// The first crossing or touch (closer than tol) between edges that are not neighbours in
// one loop, or a loop doubling back on itself; none for a valid set of boundary loops.
std::optional<Crossing> find_crossing(const std::vector<std::vector<Vec2d>>& loops, double tol);

}  // namespace sphcast
