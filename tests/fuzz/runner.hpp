#pragma once
// Runs fuzz cases against one target, each under the watchdog, and collects what failed.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "contract.hpp"
#include "watchdog.hpp"

namespace sphcast::fuzz {

using Target = std::function<Verdict(std::uint64_t case_seed)>;

struct Failure {
    std::uint64_t case_seed = 0;
    std::string violation;
    std::string input;
};

struct RunSummary {
    std::size_t cases = 0;
    std::vector<Failure> failures;
    double seconds = 0;
    double slowest_seconds = 0;  // one case's, to spot inputs that come near a hang
    std::uint64_t slowest_seed = 0;
};

// Cases case_seed(run_seed, 0), (run_seed, 1), ... until `count` have run or `budget_s`
// seconds have passed (0: no time limit). With `trace`, each case's seed is written there
// before it runs, so that a crash names its case.
RunSummary run_cases(const std::string& name, const Target& target, std::uint64_t run_seed, std::size_t count,
                     double budget_s, Watchdog& watchdog, std::FILE* trace = nullptr);

// "0x..." as the command line's --replay takes it.
std::string seed_text(std::uint64_t seed);

}  // namespace sphcast::fuzz
