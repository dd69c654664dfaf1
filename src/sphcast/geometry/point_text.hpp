#pragma once
// Coordinates as error messages show them: "(x, y)" to six significant digits, in file units.
#include <cstdio>
#include <string>

#include "sphcast/geometry/outline.hpp"

namespace sphcast {

inline std::string coordinate_text(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x == 0 ? 0.0 : x);  // no "-0"
    return buf;
}

inline std::string point_text(const Vec2d& p) {
    std::string s(1, '(');  // appended piecewise: GCC 12 misreports "(" + string&& (-Wrestrict)
    s += coordinate_text(p[0]);
    s += ", ";
    s += coordinate_text(p[1]);
    s += ')';
    return s;
}

}  // namespace sphcast
