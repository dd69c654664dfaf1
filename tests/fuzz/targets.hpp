#pragma once
// The fuzz targets over the inputs shipped in the source tree, by name: case, dxf, stl.
#include <filesystem>
#include <string>
#include <vector>

#include "runner.hpp"

namespace sphcast::fuzz {

struct NamedTarget {
    std::string name;
    std::string extension;  // for files holding a failing input
    Target run;
};

// Scratch files for the geometry readers go into `scratch_dir`, which must exist.
std::vector<NamedTarget> shipped_targets(const std::filesystem::path& source_dir,
                                         const std::filesystem::path& scratch_dir);

}  // namespace sphcast::fuzz
