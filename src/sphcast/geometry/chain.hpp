#pragma once
// Joins drawing entities (already polylines) end to end into closed loops and open paths.
#include <vector>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

struct Piece {
    std::vector<Vec2d> points;
    bool closed = false;  // a loop on its own (circle, closed polyline); first point not repeated
};

struct Chains {
    std::vector<std::vector<Vec2d>> loops;  // first point not repeated
    std::vector<std::vector<Vec2d>> open;   // paths whose ends meet nothing
};

// Ends closer than tol are one point. Throws InputError when three or more ends meet at one
// point (the outline branches there). Output order follows the input order.
Chains chain_pieces(const std::vector<Piece>& pieces, double tol);

}  // namespace sphcast
