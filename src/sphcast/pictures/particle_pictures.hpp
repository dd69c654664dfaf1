#pragma once
// Turns the solver's state into pictures: a particle snapshot as a PlotFrame (2D as is, 3D as
// a shaded orthographic projection) and the fill-time map as a GridImage.
#include <string>
#include <vector>

#include "sphcast/analysis/occupancy.hpp"
#include "sphcast/pictures/plot_frame.hpp"
#include "sphcast/pictures/projection.hpp"
#include "sphcast/core/particles.hpp"
#include "sphcast/solver/distribution.hpp"

namespace sphcast {

enum class PictureField { pressure, speed, temperature };

PictureField picture_field_of(const std::string& name);  // "pressure" | "speed" | "temperature"

// What particle_frame reads of the particles, so that a distributed run gathers no more for a
// picture: the melt's positions and the field's source (a gather brings the ids anyway, by
// which the discs are painted), and in 2D the walls' positions.
template <int D>
GatherSelection picture_selection(PictureField field) {
    const char* source = field == PictureField::pressure ? "pressure" : field == PictureField::speed ? "velocity" : "temperature";
    return {{"position", source}, D == 2};
}

// Fluid particles coloured by the field, wall particles grey, the die outlines on top; in
// 3D seen along view.direction.
template <int D>
PlotFrame particle_frame(const Particles<D>& p, PictureField field, double dp,
                         const std::vector<std::vector<Vec<D, double>>>& outlines, const std::string& title,
                         const OrthoView& view = {});

// "t = 7.15 ms   fill 23.4 %" (the fill part only when fill >= 0).
std::string snapshot_title(double time, double fill_fraction);

// The first time each cavity cell held metal, in ms; 2D grids only.
// A value per cavity cell (NaN: not filled, shown dark grey), e.g. the temperature at fill.
GridImage cell_value_image(const OccupancyGrid<2>& grid, const std::vector<double>& values,
                           const std::vector<std::vector<Vec<2, double>>>& outlines, const std::string& label,
                           const std::string& title);

}  // namespace sphcast
