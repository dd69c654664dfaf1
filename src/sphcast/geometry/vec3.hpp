#pragma once
// Helpers for the double-precision 3D vectors (Vec3d) of the geometry code.
#include <cmath>

#include "sphcast/core/vec.hpp"

namespace sphcast {

inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// a / |a|, or zero for a zero vector.
inline Vec3d unit_or_zero(const Vec3d& a) {
    const double n = norm(a);
    return n > 0 ? a * (1 / n) : Vec3d{};
}

// Componentwise minimum and maximum.
inline Vec3d min_of(Vec3d a, const Vec3d& b) { for (int k = 0; k < 3; ++k) a[k] = std::fmin(a[k], b[k]); return a; }
inline Vec3d max_of(Vec3d a, const Vec3d& b) { for (int k = 0; k < 3; ++k) a[k] = std::fmax(a[k], b[k]); return a; }

}  // namespace sphcast
