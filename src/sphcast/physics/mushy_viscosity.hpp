#pragma once
// The melt's viscosity in the freezing range: solid grains raise it, and past a rigidity
// fraction the metal no longer flows.
//   mu = mu_l (1 - f_s / f_r)^(-2.5 f_r),  f_s < f_r
// Krieger & Dougherty (1959), Trans. Soc. Rheol. 3, 137, for a suspension whose packing limit
// is the rigidity fraction f_r (the intrinsic viscosity 2.5 is Einstein's); used for the mushy
// zone of alloys below coherency e.g. by Ilegbusi & Mat (1998), J. Mater. Process. Technol. It
// is capped at `cap` times mu_l, where the particle is a step from being held rigid anyway
// (the viscous time step follows the largest value reached). At f_s >= f_r the particle is
// held at rest (solver/heat_transfer.hpp): Flemings' critical fraction at which flow stops.
#include <algorithm>
#include <cmath>

namespace sphcast {

struct MushyViscosity {
    double liquid = 0;          // mu_l [Pa s]
    double rigid_fraction = 1;  // f_r
    double cap = 1000;

    bool rigid(double solid_fraction) const { return solid_fraction >= rigid_fraction; }
    double operator()(double solid_fraction) const {
        if (solid_fraction <= 0) return liquid;
        if (rigid(solid_fraction)) return cap * liquid;
        return std::min(cap * liquid, liquid * std::pow(1 - solid_fraction / rigid_fraction, -2.5 * rigid_fraction));
    }
};

}  // namespace sphcast
