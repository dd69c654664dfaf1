#pragma once
// Colour maps for pictures: a value fraction t in [0, 1] to an sRGB colour.
namespace sphcast {

struct Colour {
    double r = 0, g = 0, b = 0;  // sRGB components in [0, 1]
};

enum class ColourScale {
    // Viridis-like, dark purple to yellow with lightness rising steadily: magnitudes read
    // the same in greyscale print and for colour-blind readers. Speed, fill time, density.
    sequential,
    // Blue through light grey to red around the middle: for signed quantities such as
    // pressure, where the sign matters as much as the size.
    diverging,
};

struct ColourMap {
    ColourScale scale = ColourScale::sequential;

    // t outside [0, 1] is clamped; NaN maps like 0.
    Colour map(double t) const;
};

}  // namespace sphcast
