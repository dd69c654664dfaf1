#pragma once
// Where the inlet particles sit across the gate: a segment in 2D, a rectangle or a circle in
// 3D. Rows of these particles enter `row_spacing` apart, each particle carrying the volume
// gate area x row_spacing / count, so the inlet delivers exactly velocity x gate area of melt
// (Sec. 4.1.2) while the particles keep the lattice's volume.
#include <vector>

#include "sphcast/core/vec.hpp"

namespace sphcast {

template <int D>
struct InletShape {
    Vec<D, double> centre{};                  // on the gate (the control line / plane)
    Vec<D, double> normal{};                  // unit, pointing into the cavity
    std::vector<Vec<D, double>> offsets;      // in-plane position of each particle from the centre
    double gate_measure = 0;                  // gate width (2D) or area (3D)
    double row_spacing = 0;                   // distance between spawned rows, about dp

    double particle_volume() const { return gate_measure * row_spacing / double(offsets.size()); }
};

// 2D: `width` across, particles at equal spacing width/n with n = round(width/dp), half a
// spacing from each end.
InletShape<2> segment_inlet(const Vec<2, double>& centre, const Vec<2, double>& normal, double width, double dp);

// 3D: a width x height rectangle; `width_axis` gives the direction of the width (any vector
// not along the normal; it is projected onto the gate plane).
InletShape<3> rectangle_inlet(const Vec<3, double>& centre, const Vec<3, double>& normal, const Vec<3, double>& width_axis,
                              double width, double height, double dp);

// 3D: a circle of `radius`, particles on a square lattice of spacing dp at least dp/4 inside
// the rim; of the two lattice placements (node or cell centre at the middle) the one whose
// count best matches the area. The row spacing makes up the remaining mismatch.
InletShape<3> circle_inlet(const Vec<3, double>& centre, const Vec<3, double>& normal, double radius, double dp);

}  // namespace sphcast
