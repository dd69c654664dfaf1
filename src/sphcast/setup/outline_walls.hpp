#pragma once
// Lennard-Jones wall particles along a 2D die outline (geometry/outline.hpp), in metres.
#include <vector>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

struct WallParticle2 {
    Vec2d position;
    Vec2d normal;      // unit, pointing into the fluid
    double depth = 0;  // distance behind the wall surface; 0 on it
};

// `rows` layers behind every wall, layer k at distance k dp from the wall curve (layer 0 on
// it), particles at most dp apart along each layer and none closer than dp / 2 to another
// or inside the cavity. duct_length > 0 adds the walls of a straight feeding duct upstream
// of the inlet, running from each inlet end against the inlet normal for that length.
// Output order is layer by layer, wall by wall, along each wall: the same for the same input.
// Throws InputError for dp <= 0, rows < 1, duct_length < 0 or a duct without an inlet.
std::vector<WallParticle2> place_outline_walls(const Outline2D& outline, double dp, int rows, double duct_length);

}  // namespace sphcast
