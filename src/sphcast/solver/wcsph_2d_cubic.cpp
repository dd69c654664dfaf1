#include "sphcast/solver/wcsph_scheme.hpp"

template std::unique_ptr<sphcast::Scheme<2>> sphcast::make_wcsph_scheme<2, sphcast::CubicSplineKernel<2>>(const sphcast::SolverConfig&);
