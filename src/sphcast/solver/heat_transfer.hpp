#pragma once
// Heat transfer and solidification beside the flow: the melt carries its specific enthalpy
// (physics/enthalpy.hpp) and conducts (physics/heat_conduction.hpp, Cleary & Monaghan 1999);
// the die either conducts too, its wall particles carrying their own enthalpy, or is held at
// its temperature behind an interface heat-transfer coefficient h_c. A model
// (solver/model.hpp): its fields are integrated by the leapfrog like the flow's.
//
// Enthalpy is kept relative to the melt's at the pour temperature (and the die's at its initial
// temperature): in single precision a particle's change in a step, often below a millionth of
// c_p T, would otherwise round away. The inlet's new rows enter with zero, at the pour temperature.
//
// Its passes in a step:
//   before the flow's passes (prepare):
//     every melt particle   T, solid fraction, volume, viscosity   (physics/mushy_viscosity.hpp)
//   after them (rates):
//     melt <- melt, inlet   conduction                        Cleary & Monaghan (1999)
//     melt <- die           conduction, or h_c A (T - T_die)  (physics/heat_conduction.hpp)
//     die <- melt, die      conduction, for die particles within a cell of heat
//     melt past the rigidity fraction   held at rest
#include <memory>

#include "sphcast/solver/config.hpp"
#include "sphcast/solver/model.hpp"

namespace sphcast {

// The model for the case's kernel; declares and initialises its fields on the groups.
template <int D>
std::shared_ptr<Model<D>> make_heat_transfer(const SolverConfig& c);

// The models the physics needs (heat transfer when the case has it), then `extra`.
template <int D>
Models<D> physics_models(const SolverConfig& c, Models<D> extra = {}) {
    if (c.thermal.enabled) extra.insert(extra.begin(), make_heat_transfer<D>(c));
    return extra;
}

// The temperature of melt whose enthalpy field holds e, and of a conducting die's particle.
inline double melt_temperature(const ThermalConfig& t, double e) {
    return t.melt.temperature(t.melt.enthalpy(t.pour_temperature) + e);
}
inline double die_temperature(const ThermalConfig& t, double e) { return t.die_temperature + e / t.die_specific_heat; }

}  // namespace sphcast
