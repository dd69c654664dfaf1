#pragma once
// The readers' contract under fuzzing: either return, or throw InputError whose message
// names the input (any of `names`). Anything else is a violation, described for the report.
#include <functional>
#include <string>
#include <vector>

namespace sphcast::fuzz {

// Empty when the contract held.
std::string contract_violation(const std::function<void()>& read, const std::vector<std::string>& names);

// One fuzz case: the input it fed (for replay files) and what went wrong, if anything.
struct Verdict {
    std::string input;
    std::string violation;
};

}  // namespace sphcast::fuzz
