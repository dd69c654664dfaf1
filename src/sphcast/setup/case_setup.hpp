#pragma once
// Everything a run starts from, built from the case: particles (walls, fluid, inlet), the
// inlet itself, and the cavity the fill analysis watches (from the die drawing, if any).
#include <functional>
#include <optional>
#include <vector>

#include "sphcast/case/case.hpp"
#include "sphcast/geometry/outline.hpp"
#include "sphcast/inlet/inlet.hpp"
#include "sphcast/setup/box_setup.hpp"

namespace sphcast {

template <int D>
struct Cavity {
    std::function<bool(const Vec<D, double>&)> inside;
    Vec<D, double> min{}, max{};
    std::vector<std::vector<Vec<D, double>>> outlines;  // wall polylines, for pictures
    double measure = 0;                                  // area (2D) or volume (3D)
};

template <int D>
struct CaseSetup {
    ParticleSet<D> particles;
    Domain<D> domain;
    std::optional<Inlet<D>> inlet;
    std::optional<Cavity<D>> cavity;  // set when the case has a die drawing
};

template <int D>
CaseSetup<D> build_case_setup(const Case& c);

}  // namespace sphcast
