#pragma once
// Shortest decimal text that reads back to the same double, shared by the text writers.
#include <charconv>
#include <string>

namespace sphcast {

inline std::string shortest_text(double x) {
    char buf[32];  // the longest shortest form ("-2.2250738585072014e-308") is 24 chars
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

}  // namespace sphcast
