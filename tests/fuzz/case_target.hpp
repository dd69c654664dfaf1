#pragma once
// Fuzz target for the case reader: the shipped cases, edited at byte, line and value level,
// with random --set overrides, and plain garbage.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "contract.hpp"

namespace sphcast::fuzz {

struct CaseFile {
    std::string label;  // the file's path: relative geometry paths resolve from it
    std::string text;
};

// cases/*.yaml under the source tree, in name order.
std::vector<CaseFile> shipped_cases(const std::filesystem::path& source_dir);

Verdict fuzz_case_reader(const std::vector<CaseFile>& corpus, std::uint64_t seed);

}  // namespace sphcast::fuzz
