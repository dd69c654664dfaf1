#pragma once
// Runs a case from set-up to summary and writes its outputs into one folder:
// case.yaml, series.csv, summary.json and particles/*.vtu with particles.pvd.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "sphcast/case/case.hpp"

namespace sphcast {

struct RunOptions {
    std::filesystem::path out_dir = "out";
    bool overwrite = false;  // replace an earlier run's files in out_dir
    bool write_files = true; // false: run in memory only (tests, benchmarks)
    std::function<void(const std::string&)> progress;  // called with one line now and then
};

// Figures a run reports: counts, timings and, where the case defines a validation, its errors.
struct RunReport {
    std::map<std::string, double> figures;
    double at(const std::string& key) const;
};

RunReport run_case(const Case& c, const RunOptions& options);

// Refuses to write into a folder that holds an earlier run unless overwrite is set.
void prepare_output_folder(const std::filesystem::path& dir, bool overwrite);

}  // namespace sphcast
