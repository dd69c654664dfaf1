#include "runner.hpp"

#include <chrono>
#include <cstdio>

#include "mutator.hpp"

namespace sphcast::fuzz {

std::string seed_text(std::uint64_t seed) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(seed));
    return buf;
}

RunSummary run_cases(const std::string& name, const Target& target, std::uint64_t run_seed, std::size_t count,
                     double budget_s, Watchdog& watchdog, std::FILE* trace) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
    RunSummary summary;
    for (std::size_t i = 0; i < count && (budget_s <= 0 || since(start) < budget_s); ++i) {
        const std::uint64_t seed = case_seed(run_seed, i);
        watchdog.arm(name + " case " + seed_text(seed) + " (replay: sphcast_fuzz --target " + name + " --replay " +
                     seed_text(seed) + ")");
        if (trace) {
            std::fprintf(trace, "%s %s\n", name.c_str(), seed_text(seed).c_str());
            std::fflush(trace);
        }
        const auto t0 = clock::now();
        Verdict v = target(seed);
        const double took = since(t0);
        watchdog.disarm();
        ++summary.cases;
        if (took > summary.slowest_seconds) {
            summary.slowest_seconds = took;
            summary.slowest_seed = seed;
        }
        if (!v.violation.empty()) summary.failures.push_back({seed, std::move(v.violation), std::move(v.input)});
    }
    summary.seconds = since(start);
    return summary;
}

}  // namespace sphcast::fuzz
