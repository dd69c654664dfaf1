#pragma once
// Wall particles placed from a surface mesh do not sit on a lattice: they crowd at edges,
// corners and where the duct meets the die. With the lattice mass rho0 dp^3 each, crowded
// walls would count as extra solid in the wall terms of Eqs. 5 and 6 and compress fluid that
// merely flows past them. Each wall particle therefore gets the mass that makes the walls'
// kernel sum at its place equal that of a flat lattice wall at the same depth.
#include "sphcast/core/particle_group.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {

// Kernel sum over a flat wall of `rows` lattice layers (spacing dp, layer j at depth
// (j + 1/2) dp), seen from a particle of layer k.
template <int D>
double lattice_wall_kernel_sum(const CubicSplineKernel<D>& kernel, double dp, int rows, int k);

// Rescales the masses of the wall particles [begin, end) of the wall group as described
// above; the ratio to rho0 dp^D is kept within [1/4, 2].
template <int D>
void equalise_wall_masses(ParticleGroup& walls, std::size_t begin, std::size_t end, double dp, double rho0,
                          const CubicSplineKernel<D>& kernel, int rows);

}  // namespace sphcast
