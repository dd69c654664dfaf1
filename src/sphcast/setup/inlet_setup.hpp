#pragma once
// The case's inlet (Sec. 4.1.2) as an Inlet: its gate shape and its shot profile.
#include <optional>

#include "sphcast/case/case.hpp"
#include "sphcast/inlet/inlet.hpp"

namespace sphcast {

// The gate given by centre, normal and size in the case (segment, rectangle, circle).
template <int D>
InletShape<D> inlet_shape_of(const Case& c);

// The shot profile in gate velocities; gate_measure is the gate width (2D) or area (3D).
ShotProfile shot_profile_of(const Case& c, double gate_measure);

// Builds the inlet from its shape and adds its particles; nullopt when the case has none.
template <int D>
std::optional<Inlet<D>> place_inlet(const Case& c, InletShape<D> shape, Particles<D>& p);
// The same without its particles (Inlet::place adds them).
template <int D>
std::optional<Inlet<D>> inlet_of(const Case& c, InletShape<D> shape);

}  // namespace sphcast
