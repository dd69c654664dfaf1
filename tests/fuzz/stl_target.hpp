#pragma once
// Fuzz target for the STL reader, alone and through read_cad (weld, closedness, orientation):
// binary files with lying triangle counts and non-finite floats, ASCII files edited as text.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "contract.hpp"

namespace sphcast::fuzz {

// A unit cube, 12 facets, outward normals.
std::string ascii_cube();
std::string binary_cube();

// `corpus` holds whole STL files (binary or ASCII); `scratch` must end in ".stl".
Verdict fuzz_stl_reader(const std::vector<std::string>& corpus, const std::filesystem::path& scratch,
                        std::uint64_t seed);

}  // namespace sphcast::fuzz
