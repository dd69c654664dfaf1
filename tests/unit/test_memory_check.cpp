// The memory estimate that refuses a die too large for this machine before allocating.
#include <gtest/gtest.h>

#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/setup/memory_check.hpp"


namespace {

// A die too large for memory is refused with the estimate and a spacing that fits.
TEST(MemoryCheck, RefusesADieThatWouldNotFit) {
    const sphcast::ParticleEstimate e = sphcast::estimate_particles(3, 1.0, 6.0, 1e-4, 3);  // 1 m^3 at 0.1 mm
    EXPECT_NEAR(e.fluid, 1e12, 1e6);
    EXPECT_NEAR(e.wall, 6.0 * 3 / 1e-8, 1e3);
    try {
        sphcast::check_fits_in_memory(e, 1e-4, 3, "huge.step");
        ADD_FAILURE() << "a 1e12-particle die was accepted";
    } catch (const sphcast::InputError& err) {
        const std::string m = err.what();
        EXPECT_NE(m.find("huge.step: at particles.spacing = 0.0001 m the die needs about 1e+12 particles"), std::string::npos) << m;
        EXPECT_NE(m.find("raise particles.spacing to"), std::string::npos) << m;
    }
    EXPECT_NO_THROW(sphcast::check_fits_in_memory(sphcast::estimate_particles(2, 0.0163, 1.17, 0.0008, 3), 0.0008, 2, "s.dxf"));
}

}  // namespace
