#include "sphcast/solver/scheme.hpp"

#include "sphcast/physics/kernel.hpp"
#include "sphcast/solver/paper_scheme.hpp"

namespace sphcast {

template <int D>
std::unique_ptr<Scheme<D>> make_scheme(const SolverConfig& c) {
    switch (c.kernel) {
        case KernelChoice::cubic_spline: return std::make_unique<PaperScheme<D, CubicSplineKernel<D>>>(c);
    }
    throw std::logic_error("make_scheme: unknown kernel");
}

template std::unique_ptr<Scheme<2>> make_scheme<2>(const SolverConfig&);
template std::unique_ptr<Scheme<3>> make_scheme<3>(const SolverConfig&);

}  // namespace sphcast
