// The enthalpy form's T(H) and f_l(H) (physics/enthalpy.hpp): they invert H(T) exactly on the
// linear freezing range, on a table f_l(T), and for a pure metal.
#include <gtest/gtest.h>

#include <cmath>

#include "sphcast/physics/enthalpy.hpp"

namespace sphcast {
namespace {

TEST(Enthalpy, TemperatureInvertsTheEnthalpyAcrossTheFreezingRange) {
    const PhaseChange linear{1080, 540, 595, 389e3};
    PhaseChange table = linear;
    table.liquid_fraction_table = {{540, 0}, {560, 0.1}, {577, 0.5}, {595, 1}};
    for (const PhaseChange* m : {&linear, static_cast<const PhaseChange*>(&table)})
        for (double T = 500; T <= 650; T += 2.5) {
            const double H = m->enthalpy(T);
            EXPECT_NEAR(m->temperature(H), T, 1e-9 * T) << T;
        }
    // f_l between the table's points is linear in T, and H rises by L f_l on top of c_p T.
    EXPECT_NEAR(table.liquid_fraction(table.enthalpy(568.5)), 0.3, 1e-12);
    EXPECT_NEAR(table.liquid_fraction(table.enthalpy(586)), 0.75, 1e-12);
    EXPECT_NEAR(table.enthalpy(577) - 1080 * 577, 0.5 * 389e3, 1e-6);
    EXPECT_NEAR(linear.liquid_fraction(linear.enthalpy(567.5)), 0.5, 1e-12);
    EXPECT_EQ(table.liquid_fraction(table.enthalpy(530)), 0);
    EXPECT_EQ(table.liquid_fraction(table.enthalpy(600)), 1);
}

// A pure metal (solidus = liquidus) holds its melting point while the latent heat goes.
TEST(Enthalpy, PureMetalFreezesAtOneTemperature) {
    const PhaseChange pure{1.0, 0.0, 0.0, 10.0};
    EXPECT_EQ(pure.enthalpy(0.0), 10.0);  // at T_m: liquid
    EXPECT_EQ(pure.temperature(4.0), 0.0);
    EXPECT_NEAR(pure.liquid_fraction(4.0), 0.4, 1e-12);
    EXPECT_EQ(pure.temperature(-1.0), -1.0);
    EXPECT_EQ(pure.temperature(12.0), 2.0);
}

}  // namespace
}  // namespace sphcast
