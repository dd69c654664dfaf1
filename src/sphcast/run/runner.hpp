#pragma once
// Runs a case from set-up to summary and writes its outputs into one folder:
// case.yaml, series.csv, summary.json and particles/*.vtu with particles.pvd.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "sphcast/case/case.hpp"
#include "sphcast/run/checkpoint_schedule.hpp"

namespace sphcast {

struct RunOptions {
    std::filesystem::path out_dir = "out";
    bool overwrite = false;  // replace an earlier run's files in out_dir
    bool write_files = true; // false: run in memory only (tests, benchmarks)
    std::function<void(const std::string&)> progress;  // called with one status line now and then
    double progress_seconds = 5;                         // wall time between status lines
    std::function<void(const std::string&)> verbose;    // each snapshot and checkpoint, when set
    // Checkpoints to out_dir/checkpoint.bin, in a distributed run with a part file per process
    // (run/checkpoint_file.hpp; needs write_files); one is always written when the run stops
    // early (SIGINT/SIGTERM, stop_after_steps).
    CheckpointEvery checkpoint_every;
    std::size_t stop_after_steps = 0;  // > 0: stop after this many steps of this call (tests)
};

// Figures a run reports: counts, timings and, where the case defines a validation, its errors.
struct RunReport {
    std::map<std::string, double> figures;
    bool stopped_early = false;  // a checkpoint was written and the run can be resumed
    int stop_signal = 0;         // the signal that stopped it, 0 if none
    double at(const std::string& key) const;
};

RunReport run_case(const Case& c, const RunOptions& options);

// Continues the run in dir from dir/checkpoint.bin and dir/case.yaml, appending to its
// outputs; `threads` > 0 overrides the case's thread count (results do not depend on it).
// Throws InputError if the checkpoint is missing, damaged or of another case.
RunReport resume_case(const std::filesystem::path& dir, RunOptions options, int threads = 0);

// Refuses to write into a folder that holds an earlier run unless overwrite is set.
void prepare_output_folder(const std::filesystem::path& dir, bool overwrite);

}  // namespace sphcast
