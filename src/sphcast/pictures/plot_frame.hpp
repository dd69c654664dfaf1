#pragma once
// What a picture shows, in world coordinates (metres, or whatever unit the caller uses
// consistently): the input of the PNG writers in png.hpp. Nothing here knows the solver.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sphcast/core/vec.hpp"
#include "sphcast/pictures/colour_map.hpp"

namespace sphcast {

using Polyline = std::vector<Vec2d>;

struct PlotDisc {
    double x = 0, y = 0;
    double value = 0;  // coloured through the frame's colour map and value range
};

// One snapshot: fluid discs, wall points, outlines, colour range and labels.
struct PlotFrame {
    std::vector<PlotDisc> discs;
    double disc_radius = 0;      // world units; never drawn smaller than about a pixel
    std::vector<double> shade;   // empty, or one per disc in [0, 1]: the colour is scaled
                                 // by it (lighting of a projected 3D set)
    std::vector<double> depth;   // empty, or one per disc, larger = farther from the viewer:
                                 // discs are then drawn far to near (painter's algorithm)
    std::vector<Vec2d> walls;    // grey discs, drawn beneath the fluid
    double wall_radius = 0;      // world units; 0: disc_radius
    std::vector<Polyline> outlines;  // dark lines drawn over everything (die contour)
    std::optional<double> vmin, vmax;  // unset: 1st / 99th percentile of the disc values
    std::string value_label;     // colour-bar label with unit, e.g. "pressure [kPa]"
    std::string title;           // e.g. "t = 7.15 ms   fill 23.4 %"
    ColourMap colours;
};

// A scalar field on a regular grid of square cells, e.g. the fill-time map.
struct GridImage {
    // Marks a cell of the cavity that the fluid never reached (drawn dark grey).
    static constexpr double never_filled = std::numeric_limits<double>::infinity();

    int nx = 0, ny = 0;
    Vec2d origin;      // lower-left corner of cell (0, 0)
    double cell = 0;   // edge length of a cell, world units
    std::vector<double> values;  // nx * ny, x fastest: values[j * nx + i]; NaN: not part of
                                 // the cavity (white); never_filled: dark grey
    std::vector<Polyline> outlines;
    std::optional<double> vmin, vmax;  // unset: 1st / 99th percentile of the finite values
    std::string value_label;     // e.g. "fill time [ms]"
    std::string title;
    ColourMap colours;
};

struct WorldBox {
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};

struct PictureOptions {
    int width_px = 1200;            // the height follows from the world box (equal aspect)
    std::optional<WorldBox> world;  // unset: bounding box of the content plus margin
    double margin = 0.04;           // fraction of the larger content extent added on each
                                    // side of the automatic box; an explicit box is kept as is
    std::string heading;            // overall heading of a sheet (write_sheet_png only)
};

}  // namespace sphcast
