#pragma once
// What a pass knows of one particle i and a neighbour j (or a pack of neighbours
// j, j+1, ..., one per lane), as the loop layer hands it to a term's pair function.
#include <cstddef>

#include "sphcast/core/simd.hpp"
#include "sphcast/core/vec.hpp"

namespace sphcast {

// eta^2 = 0.01 h^2, which keeps the pair factors of Laplacians (Brookshaw 1985) and of density
// diffusion finite as r_ij -> 0.
inline real laplacian_eta2(real h) { return real(0.01) * h * h; }

template <int D, class R>
struct Pair {
    std::size_t i = 0;  // the target particle, in its group
    std::size_t j = 0;  // the neighbour in the first lane, in the source group
    Mask<R> near{};     // lanes that hold a neighbour: within the support and not i itself
    Vec<D, R> x_ij{};   // x_i - x_j, shifted to the nearest periodic image
    R r2{}, r{};
    R dw{};             // dW/dr / r of the pass's kernel, so grad_i W_ij = x_ij dw
    R w{};              // W_ij, filled when a term of the pass asks for it

    Vec<D, R> grad_w() const { return x_ij * dw; }

    // x_ij . grad_i W_ij / (r_ij^2 + eta2), the pair factor of Brookshaw's (1985) SPH Laplacian,
    // nabla^2 A_i ~ 2 sum_j V_j (A_i - A_j) F_ij; eta2 from laplacian_eta2.
    R laplacian_factor(real eta2) const { return r2 * dw / (r2 + eta2); }

    // The neighbours' value of a source field (a ScalarRef, VectorRef or TensorRef).
    template <class Ref>
    auto of(const Ref& field) const { return field.template load<R>(j); }
};

}  // namespace sphcast
