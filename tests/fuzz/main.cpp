// sphcast_fuzz: the fuzz targets for longer than the unit tests allow, with a fresh random
// run seed each time (printed, and fixed with --seed) and every failing input saved.
//   sphcast_fuzz [--target case|dxf|stl|all] [--seconds S] [--iterations N] [--seed X]
//   sphcast_fuzz --target T --replay CASE_SEED     runs one case again, saving its input
//   --trace 1 prints each case's seed to stderr before it runs: the last one crashed.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "runner.hpp"
#include "targets.hpp"
#include "../support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace sphcast::fuzz;

namespace {

struct Options {
    std::string target = "all";
    double seconds = 60;
    std::size_t iterations = 0;  // 0: as many as fit in `seconds`
    std::uint64_t seed = std::random_device{}() * 0x100000001ull ^ std::random_device{}();
    bool replay = false;
    std::uint64_t replay_seed = 0;
    fs::path failures_dir = "fuzz-failures";
    bool trace = false;
};

[[noreturn]] void usage(const std::string& problem) {
    std::fprintf(stderr, "sphcast_fuzz: %s\nusage: sphcast_fuzz [--target case|dxf|stl|all] [--seconds S] "
                         "[--iterations N] [--seed X] [--replay CASE_SEED] [--failures DIR] [--trace 1]\n", problem.c_str());
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc) usage("'" + arg + "' needs a value");
        const std::string value = argv[++i];
        try {
            if (arg == "--target") o.target = value;
            else if (arg == "--seconds") o.seconds = std::stod(value);
            else if (arg == "--iterations") o.iterations = std::stoull(value);
            else if (arg == "--seed") o.seed = std::stoull(value, nullptr, 0);
            else if (arg == "--replay") o.replay = true, o.replay_seed = std::stoull(value, nullptr, 0);
            else if (arg == "--failures") o.failures_dir = value;
            else if (arg == "--trace") o.trace = value == "1";
            else usage("unknown option '" + arg + "'");
        } catch (const std::logic_error&) {
            usage("'" + value + "' is not a valid value for " + arg);
        }
    }
    return o;
}

void save(const NamedTarget& t, const Failure& f, const fs::path& dir) {
    fs::create_directories(dir);
    const fs::path file = dir / (t.name + "-" + seed_text(f.case_seed) + t.extension);
    std::ofstream(file, std::ios::binary) << f.input;
    std::printf("%s case %s: %s\n  input saved to %s\n  replay: sphcast_fuzz --target %s --replay %s\n",
                t.name.c_str(), seed_text(f.case_seed).c_str(), f.violation.c_str(), file.c_str(), t.name.c_str(),
                seed_text(f.case_seed).c_str());
}

// One case by its seed; its input is saved whatever the outcome, to look at or to bisect.
int replay(const NamedTarget& t, std::uint64_t case_seed, const fs::path& failures_dir) {
    const auto start = std::chrono::steady_clock::now();
    const Verdict v = t.run(case_seed);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s case %s took %.3f s\n", t.name.c_str(), seed_text(case_seed).c_str(), took);
    save(t, {case_seed, v.violation.empty() ? "contract holds" : v.violation, v.input}, failures_dir);
    return v.violation.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    const sphcast::test::TempDir scratch("fuzz");
    std::vector<NamedTarget> targets;
    for (auto& t : shipped_targets(SPHCAST_SOURCE_DIR, scratch.path()))
        if (o.target == "all" || o.target == t.name) targets.push_back(std::move(t));
    if (targets.empty()) usage("unknown target '" + o.target + "'");
    if (o.replay) {
        if (targets.size() != 1) usage("--replay needs one --target");
        return replay(targets.front(), o.replay_seed, o.failures_dir);
    }
    std::printf("sphcast_fuzz: run seed %s (rerun with --seed %s)\n", seed_text(o.seed).c_str(), seed_text(o.seed).c_str());
    std::fflush(stdout);
    Watchdog watchdog(std::chrono::seconds(30));
    std::size_t failed = 0;
    for (const NamedTarget& t : targets) {
        const std::size_t count = o.iterations ? o.iterations : SIZE_MAX;
        const RunSummary s = run_cases(t.name, t.run, o.seed, count, o.iterations ? 0 : o.seconds / targets.size(), watchdog,
                                       o.trace ? stderr : nullptr);
        std::printf("%-4s %8zu cases in %6.1f s, %zu failed; slowest case %.3f s (%s)\n", t.name.c_str(), s.cases,
                    s.seconds, s.failures.size(), s.slowest_seconds, seed_text(s.slowest_seed).c_str());
        for (const Failure& f : s.failures) save(t, {f.case_seed, "FAILED: " + f.violation, f.input}, o.failures_dir);
        failed += s.failures.size();
        std::fflush(stdout);
    }
    return failed == 0 ? 0 : 1;
}
