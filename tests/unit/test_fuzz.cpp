// Fuzzing in the unit tests: thousands of mutated case files, DXF drawings and STL files
// from fixed seeds, so a failure replays exactly (sphcast_fuzz --target T --replay SEED).
// Every input must read or throw InputError naming the file; nothing else, no hang.
#include <gtest/gtest.h>

#include <chrono>

#include "../fuzz/runner.hpp"
#include "../fuzz/targets.hpp"
#include "../support/temp_dir.hpp"

namespace sphcast::fuzz {
namespace {

void expect_contract_holds(const std::string& name, std::size_t count, std::uint64_t run_seed) {
    const test::TempDir scratch("fuzz-test-" + name);
    for (const NamedTarget& t : shipped_targets(SPHCAST_SOURCE_DIR, scratch.path())) {
        if (t.name != name) continue;
        Watchdog watchdog(std::chrono::seconds(20));
        const RunSummary s = run_cases(t.name, t.run, run_seed, count, 0, watchdog);
        EXPECT_EQ(s.cases, count);
        for (const Failure& f : s.failures)
            ADD_FAILURE() << name << " case " << seed_text(f.case_seed) << ": " << f.violation
                          << "\n  replay: sphcast_fuzz --target " << name << " --replay " << seed_text(f.case_seed);
        // Far above a normal case (milliseconds): a slow input is a hang in the making.
        EXPECT_LT(s.slowest_seconds, 2.0) << "case " << seed_text(s.slowest_seed);
        ::testing::Test::RecordProperty("seconds", std::to_string(s.seconds));
        return;
    }
    FAIL() << "no fuzz target '" << name << "'";
}

TEST(FuzzCaseReader, MutatedShippedCasesReadOrThrowInputError) { expect_contract_holds("case", 10000, 1); }

TEST(FuzzDxfReader, MutatedSChannelReadsOrThrowsInputError) { expect_contract_holds("dxf", 2000, 2); }

TEST(FuzzStlReader, MutatedCubesAndDieReadOrThrowInputError) { expect_contract_holds("stl", 2000, 3); }

}  // namespace
}  // namespace sphcast::fuzz
