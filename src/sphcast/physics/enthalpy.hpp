#pragma once
// The energy equation in enthalpy form: a particle carries its specific enthalpy
//   H = c_p T + L f_l(T),
// with the liquid fraction f_l rising linearly from 0 at the solidus to 1 at the liquidus, so
// the latent heat L is released across the freezing range and conduction, which moves H, keeps
// the total energy exactly (Voller & Prakash 1987; Cleary, Ha, Alguine & Nguyen 2002 for SPH).
// Between solidus and liquidus H is linear in T, so T and f_l follow from H in closed form; a
// pure metal (solidus = liquidus) freezes at one temperature while f_l goes from 1 to 0.
// A material without latent heat (the die) is the same with L = 0.
#include <algorithm>

#include "sphcast/core/vec.hpp"

namespace sphcast {

struct PhaseChange {
    double specific_heat = 1;  // c_p [J/(kg K)], solid and liquid alike
    double solidus = 0, liquidus = 0;  // [K or degC, as the case]
    double latent_heat = 0;    // L [J/kg]

    // H at solidus and liquidus.
    double solid_enthalpy() const { return specific_heat * solidus; }
    double liquid_enthalpy() const { return specific_heat * liquidus + latent_heat; }

    double enthalpy(double T) const {
        return specific_heat * T + latent_heat * std::clamp(freezing_fraction(T), 0.0, 1.0);
    }
    // f_l from H.
    double liquid_fraction(double H) const {
        const double hs = solid_enthalpy(), hl = liquid_enthalpy();
        if (H <= hs) return 0;
        if (H >= hl) return 1;
        return (H - hs) / (hl - hs);
    }
    // T from H: solid below H_s, liquid above H_l, linear between.
    double temperature(double H) const {
        const double hs = solid_enthalpy(), hl = liquid_enthalpy();
        if (H <= hs) return H / specific_heat;
        if (H >= hl) return (H - latent_heat) / specific_heat;
        return solidus + (H - hs) / (hl - hs) * (liquidus - solidus);
    }

private:
    double freezing_fraction(double T) const {
        if (liquidus <= solidus) return T >= liquidus ? 1 : 0;
        return (T - solidus) / (liquidus - solidus);
    }
};

}  // namespace sphcast
