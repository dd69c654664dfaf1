#pragma once
// How far apart the melt's particles stand: each one's distance to its nearest neighbour, in
// units of the initial spacing dp. On a lattice it is 1 (a little less under compression).
// Particles that pair up halve it while their density still reads right: the pairing
// instability of the cubic spline (Dehnen & Aly 2012, MNRAS 425; Price 2012, J. Comput. Phys.
// 231), which a scheme with little dissipation no longer damps, and the clumping of a melt
// under tension. A paired set has half the resolution its particle count suggests. Disorder
// lowers the figures too (a splashing melt's nearest distances spread over 0.4-0.9 dp), so the
// figures tell pairing only beside a flow that keeps its order, such as a tank at rest.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sphcast/core/exact_sum.hpp"
#include "sphcast/core/particle_group.hpp"

namespace sphcast {

struct NeighbourSpacing {
    double mean = 0;          // over the particles with a neighbour within 2 dp [dp]
    double min = 0;           // [dp]; 0 where no particle has a neighbour within 2 dp
    double paired_share = 0;  // of those particles, the share with a neighbour closer than dp / 2
    std::size_t counted = 0;  // particles with a neighbour within 2 dp (drops and sprays beyond are left out)
};

// NeighbourSpacing in parts that add up over processes: an exact sum of the nearest
// distances and counts, so the pieces of a distributed run give one process's figures bit for bit.
struct NeighbourSpacingSums {
    ExactSum nearest;                                          // [dp]
    double min = std::numeric_limits<double>::infinity();     // [dp]
    std::int64_t counted = 0, paired = 0;

    NeighbourSpacing figures() const;
};

// Over the group's particles that are its own (not ghost copies of another process's), their
// neighbours among all of its particles; the figures do not depend on the particles' order.
// Throws InputError if dp <= 0.
template <int D>
NeighbourSpacingSums neighbour_spacing_sums(const ParticleGroup& fluid, double dp);
template <int D>
NeighbourSpacing neighbour_spacing(const ParticleGroup& fluid, double dp) {
    return neighbour_spacing_sums<D>(fluid, dp).figures();
}

}  // namespace sphcast
