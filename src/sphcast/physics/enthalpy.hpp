#pragma once
// The energy equation in enthalpy form: a particle carries its specific enthalpy
//   H = c_p T + L f_l(T),
// with the liquid fraction f_l rising linearly from 0 at the solidus to 1 at the liquidus, so
// the latent heat L is released across the freezing range and conduction, which moves H, keeps
// the total energy exactly (Voller & Prakash 1987; Cleary, Ha, Alguine & Nguyen 2002 for SPH).
// Between solidus and liquidus H is linear in T (on each segment of a table f_l(T), when the
// case gives one), so T and f_l follow from H in closed form; a pure metal (solidus = liquidus)
// freezes at one temperature while f_l goes from 1 to 0.
// A material without latent heat (the die) is the same with L = 0.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "sphcast/core/vec.hpp"

namespace sphcast {

struct PhaseChange {
    double specific_heat = 1;  // c_p [J/(kg K)], solid and liquid alike
    double solidus = 0, liquidus = 0;  // [K or degC, as the case]
    double latent_heat = 0;    // L [J/kg]
    // f_l(T) as a table (T_k, f_k), T rising, f_l from 0 at solidus to 1 at liquidus,
    // piecewise linear between; empty: linear from solidus to liquidus.
    std::vector<std::pair<double, double>> liquid_fraction_table{};

    // H at solidus and liquidus.
    double solid_enthalpy() const { return specific_heat * solidus; }
    double liquid_enthalpy() const { return specific_heat * liquidus + latent_heat; }

    double enthalpy(double T) const {
        if (T >= liquidus) return specific_heat * T + latent_heat;  // first: a pure metal at T_m is liquid
        if (T <= solidus) return specific_heat * T;
        return specific_heat * T + latent_heat * fraction_at(T);
    }
    // f_l from H.
    double liquid_fraction(double H) const {
        if (H <= solid_enthalpy()) return 0;
        if (H >= liquid_enthalpy()) return 1;
        return on_segment(H).second;
    }
    // T from H: solid below H_s, liquid above H_l; between, H is linear in T on each segment of
    // the table (on the one segment from solidus to liquidus without one).
    double temperature(double H) const {
        if (H <= solid_enthalpy()) return H / specific_heat;
        if (H >= liquid_enthalpy()) return (H - latent_heat) / specific_heat;
        return on_segment(H).first;
    }

private:
    double fraction_at(double T) const {
        const auto& t = liquid_fraction_table;
        if (t.empty()) return (T - solidus) / (liquidus - solidus);
        std::size_t k = 1;
        while (k + 1 < t.size() && T > t[k].first) ++k;
        return t[k - 1].second + (T - t[k - 1].first) / (t[k].first - t[k - 1].first) * (t[k].second - t[k - 1].second);
    }
    // (T, f_l) where the freezing range's enthalpy is H, H_s < H < H_l.
    std::pair<double, double> on_segment(double H) const {
        const auto& t = liquid_fraction_table;
        std::pair<double, double> a{solidus, 0.0}, b{liquidus, 1.0};
        if (!t.empty()) {
            std::size_t k = 1;
            while (k + 1 < t.size() && H > specific_heat * t[k].first + latent_heat * t[k].second) ++k;
            a = t[k - 1];
            b = t[k];
        }
        const double ha = specific_heat * a.first + latent_heat * a.second, hb = specific_heat * b.first + latent_heat * b.second;
        const double s = (H - ha) / (hb - ha);
        return {a.first + s * (b.first - a.first), a.second + s * (b.second - a.second)};
    }
};

}  // namespace sphcast
