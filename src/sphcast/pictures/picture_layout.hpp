#pragma once
// Where things go in a picture, computed without drawing: value ranges, world boxes and
// the pixel geometry of panels and colour bar. The PNG writers draw exactly this layout,
// and callers or tests can map a world point to the pixel it lands on.
#include <optional>
#include <vector>

#include "sphcast/pictures/plot_frame.hpp"

namespace sphcast {

struct ValueRange {
    double min = 0, max = 1;  // always min < max
};

// Explicit bounds win; a missing one is the 1st (min) or 99th (max) percentile of the
// finite values, so a few splashing or spiking particles do not wash out the colours.
// Widened around the value when the data are flat, [0, 1] when there are none.
ValueRange robust_range(std::vector<double> values, std::optional<double> vmin,
                        std::optional<double> vmax);

ValueRange frame_range(const PlotFrame& frame);
// One range for all panels of a sheet, so the shared colour bar holds for each: bounds set
// by frames win (the lowest vmin, the highest vmax), the rest come from all values pooled.
ValueRange sheet_range(const std::vector<PlotFrame>& frames);
ValueRange grid_range(const GridImage& grid);

// Bounding box of what is drawn (disc and wall radii included), without margin.
WorldBox content_box(const PlotFrame& frame);
WorldBox content_box(const GridImage& grid);

struct PixelRect {
    double x = 0, y = 0, width = 0, height = 0;  // pixels, y down from the top-left corner
};

struct PanelLayout {
    PixelRect plot;           // the world box fills this rectangle
    Vec2d title_at;           // start of the title's baseline
    WorldBox world;
    double px_per_world = 1;  // one scale for x and y: equal aspect ratio

    Vec2d to_pixel(const Vec2d& w) const;  // world y up, pixel y down
};

struct PictureLayout {
    int width_px = 0, height_px = 0;
    double font_px = 0;             // size of titles and tick labels
    Vec2d heading_at;               // start of the sheet heading's baseline
    std::vector<PanelLayout> panels;  // row by row
    PixelRect colour_bar;           // range.min at the bottom edge, range.max at the top
    ValueRange range;
};

// Throw std::invalid_argument for a width below 200 or above 16000 px, columns < 1, no
// frames, or shade/depth sizes that differ from the disc count.
PictureLayout frame_layout(const PlotFrame& frame, const PictureOptions& options);
PictureLayout sheet_layout(const std::vector<PlotFrame>& frames, int columns, const PictureOptions& options);
// Also throws std::invalid_argument for nx or ny < 1, cell <= 0 or values not nx * ny.
PictureLayout grid_layout(const GridImage& grid, const PictureOptions& options);

}  // namespace sphcast
