#pragma once
// Particle set-up for simple geometry: fluid blocks, hollow wall boxes and wall planes.
#include "sphcast/case/case.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/core/particles.hpp"

namespace sphcast {

template <int D>
struct Setup {
    Particles<D> particles;
    Domain<D> domain;
};

// Walls first, then fluid. Fluid lattice nodes closer than 3/4 dp to a wall particle are
// dropped (they would sit on the wall); fluid starts at rest-state hydrostatic density.
// particles false: the groups with their fields but no particles, and the domain.
template <int D>
Setup<D> build_box_setup(const Case& c, bool particles = true);

// Rows of particles in each wall, the first on the wall surface: by default enough that a
// fluid particle one spacing from the wall has a full kernel support.
int wall_layer_count(const Case& c);

// Rows of the die's walls: wall_layer_count's, and with a conducting die (thermal) at least
// enough that the heat does not reach the last row by time.end: 3 sqrt(alpha_die t) deep,
// where the rise is 3 % of the face's (erfc 1.5); the last row is adiabatic.
int die_wall_layer_count(const Case& c);

template <int D>
Domain<D> domain_of(const Case& c);

// Whether the face of `box` normal to `axis` on `side` (-1 or +1) is listed in its `open` faces.
bool face_open(const WallBoxSpec& box, int axis, int side);

}  // namespace sphcast
