#include "sphcast/solver/scheme.hpp"

#include <stdexcept>

#include "sphcast/physics/kernel.hpp"

namespace sphcast {

// solver/wcsph_scheme.hpp; instantiated in solver/wcsph_<D>d_<kernel>.cpp.
template <int D, class Kernel>
std::unique_ptr<Scheme<D>> make_wcsph_scheme(const SolverConfig& c);

template <int D>
std::unique_ptr<Scheme<D>> make_scheme(const SolverConfig& c) {
    switch (c.kernel) {
        case KernelChoice::cubic_spline: return make_wcsph_scheme<D, CubicSplineKernel<D>>(c);
        case KernelChoice::wendland_c2: return make_wcsph_scheme<D, WendlandC2Kernel<D>>(c);
    }
    throw std::logic_error("make_scheme: unknown kernel");
}

template std::unique_ptr<Scheme<2>> make_scheme<2>(const SolverConfig&);
template std::unique_ptr<Scheme<3>> make_scheme<3>(const SolverConfig&);

}  // namespace sphcast
