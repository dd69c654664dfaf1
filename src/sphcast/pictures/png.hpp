#pragma once
// Pictures of a run without ParaView: particle snapshots, multi-panel sheets and gridded
// fields (fill-time maps) as PNG files, drawn with cairo. Each file is rendered in memory
// and written atomically, so a viewer never sees half a picture.
#include <filesystem>
#include <vector>

#include "sphcast/pictures/picture_layout.hpp"
#include "sphcast/pictures/plot_frame.hpp"

namespace sphcast {

// Fixed colours of the pictures, besides the colour map and the white background.
inline constexpr Colour wall_colour{0.62, 0.62, 0.62};
inline constexpr Colour outline_colour{0.12, 0.12, 0.12};
inline constexpr Colour never_filled_colour{0.30, 0.30, 0.30};

// One frame: white background, equal aspect, title above, vertical colour bar on the right
// labelled with frame.value_label. Geometry as frame_layout() reports it.
// Throws RunError naming path when the file cannot be written, std::invalid_argument for
// the inconsistent input listed at frame_layout().
void write_frame_png(const std::filesystem::path& path, const PlotFrame& frame, const PictureOptions& options = {});

// Several frames in rows of `columns` panels, each with its title, one world box and one
// colour range for all (sheet_range), one colour bar labelled with the first frame's
// value_label, and options.heading above. The first frame's colour map is used throughout.
void write_sheet_png(const std::filesystem::path& path, const std::vector<PlotFrame>& frames, int columns,
                     const PictureOptions& options = {});

// A gridded field with colour bar; NaN cells white, never-filled cells dark grey, outlines on
// top. Geometry as grid_layout() reports it.
void write_grid_png(const std::filesystem::path& path, const GridImage& grid, const PictureOptions& options = {});

}  // namespace sphcast
