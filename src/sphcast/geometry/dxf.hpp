#pragma once
// A 2D die outline from a DXF drawing (read with dxflib): wall entities on one layer, the
// gate as a straight segment on another, converted to metres and checked.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

struct DxfOptions {
    // Metres per drawing unit; 0: from the file's $INSUNITS (1 inch, 2 foot, 4 mm, 5 cm, 6 m),
    // millimetres when the header has none.
    double scale = 0;
    std::string wall_layer = "WALL";  // "*": every layer except inlet_layer
    std::string inlet_layer = "INLET";
    // The gate's two ends in drawing units, for files without an inlet layer; it takes
    // precedence over the inlet layer.
    std::optional<std::array<Vec2d, 2>> inlet;
    double chord_tolerance = 1e-5;  // metres: largest gap between a curve and its polyline
    double join_tolerance = 1e-6;   // entity ends closer than this times the drawing size meet
};

// Throws InputError naming the file, the problem with coordinates in drawing units and the
// fix: file missing or not DXF, no wall entities, open or crossing contours, no inlet or one
// off the outline.
Outline2D read_dxf_outline(const std::filesystem::path& file, const DxfOptions& options = {});

// Throws InputError when the inlet is narrower than three particle spacings (the inlet
// particles need at least three across), saying which spacing would do.
void check_gate_width(const Outline2D& outline, double dp, const std::string& file);

}  // namespace sphcast
