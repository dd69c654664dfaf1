#pragma once
// Everything a run starts from, built from the case: particles (walls, fluid, inlet), the
// inlet itself, and the cavity the fill analysis watches (from the die drawing, if any).
#include <functional>
#include <optional>
#include <vector>

#include "sphcast/case/case.hpp"
#include "sphcast/geometry/outline.hpp"
#include "sphcast/inlet/inlet.hpp"
#include "sphcast/core/particles.hpp"
#include "sphcast/setup/box_setup.hpp"

namespace sphcast {

template <int D>
struct Cavity {
    std::function<bool(const Vec<D, double>&)> inside;
    Vec<D, double> min{}, max{};
    std::vector<std::vector<Vec<D, double>>> outlines;  // wall polylines, for pictures
    double measure = 0;                                  // area (2D) or volume (3D)
    Vec<D, double> gate_allowance{};  // half a spacing along the inlet normal, set with an inlet

    // Fluid particles outside the cavity: leaked through a wall. Testing gate_allowance
    // further in too forgives the rows on the gate line.
    std::size_t fluid_outside(const Particles<D>& p) const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < p.fluid.size(); ++i) {
            const Vec<D> xf = vector_at<D>(p.fluid, "position", i);
            Vec<D, double> x;
            for (int a = 0; a < D; ++a) x[a] = xf[a];
            n += !inside(x) && !inside(x + gate_allowance);
        }
        return n;
    }
};

template <int D>
struct CaseSetup {
    Particles<D> particles;
    Domain<D> domain;
    std::optional<Inlet<D>> inlet;
    std::optional<Cavity<D>> cavity;  // set when the case has a die drawing
};

// particles false: everything but the particles (their groups empty, with their fields) and
// the inlet not placed (Inlet::place), for a process of a distributed run that gets its
// particles from process 0 (run/processes.hpp, set_up_case).
template <int D>
CaseSetup<D> build_case_setup(const Case& c, bool particles = true);

}  // namespace sphcast
