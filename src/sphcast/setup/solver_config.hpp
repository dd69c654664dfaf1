#pragma once
// The solver's settings (solver/config.hpp) from a case.
#include "sphcast/case/case.hpp"
#include "sphcast/solver/config.hpp"

namespace sphcast {

SolverConfig solver_config_of(const Case& c);

}  // namespace sphcast
