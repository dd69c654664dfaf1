#pragma once
// Fuzz target for the DXF reader: a trimmed copy of the S-channel drawing (units header and
// ENTITIES only, so each case stays small) edited group by group, written to a temp file.
#include <cstdint>
#include <filesystem>
#include <string>

#include "contract.hpp"

namespace sphcast::fuzz {

// The $INSUNITS header and the ENTITIES section of `dxf`, as a complete drawing.
std::string trimmed_dxf(const std::string& dxf);

// `scratch` is the file each case is written to.
Verdict fuzz_dxf_reader(const std::string& base, const std::filesystem::path& scratch, std::uint64_t seed);

}  // namespace sphcast::fuzz
