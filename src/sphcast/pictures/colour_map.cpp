#include "sphcast/pictures/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

namespace sphcast {

namespace {

// Control colours at equal steps of t, linearly interpolated in between. Nine steps are
// enough for the sequential map to stay within a few levels per channel of the smooth
// original and keep its lightness monotonic.
constexpr std::array<Colour, 9> sequential_controls{{
    {0.267, 0.004, 0.329},
    {0.278, 0.176, 0.482},
    {0.231, 0.322, 0.545},
    {0.173, 0.447, 0.557},
    {0.129, 0.569, 0.549},
    {0.157, 0.682, 0.502},
    {0.369, 0.788, 0.384},
    {0.678, 0.863, 0.188},
    {0.992, 0.906, 0.145},
}};

// Equal-lightness ends, so positive and negative values of one size look equally strong.
constexpr std::array<Colour, 5> diverging_controls{{
    {0.230, 0.299, 0.754},
    {0.553, 0.690, 0.996},
    {0.865, 0.865, 0.865},
    {0.957, 0.604, 0.482},
    {0.706, 0.016, 0.150},
}};

Colour interpolate(std::span<const Colour> controls, double t) {
    const double clamped = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
    const double pos = clamped * double(controls.size() - 1);
    const std::size_t i = std::min(std::size_t(pos), controls.size() - 2);
    const double f = pos - double(i);
    const Colour& a = controls[i];
    const Colour& b = controls[i + 1];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

}  // namespace

Colour ColourMap::map(double t) const {
    if (scale == ColourScale::diverging) return interpolate(diverging_controls, t);
    return interpolate(sequential_controls, t);
}

}  // namespace sphcast
