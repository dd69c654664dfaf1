#include "sphcast/solver/wcsph_scheme.hpp"

template std::unique_ptr<sphcast::Scheme<3>> sphcast::make_wcsph_scheme<3, sphcast::WendlandC2Kernel<3>>(const sphcast::SolverConfig&);
