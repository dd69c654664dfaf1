#pragma once
// The figures a run reports at its end (summary.json): counts, timings, memory, the density
// deviation, leaks, the inlet's mass and flow figures, the fill figures and the validation's.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "sphcast/case/case.hpp"
#include "sphcast/run/fill_monitor.hpp"
#include "sphcast/run/validation_probe.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {

using Figures = std::map<std::string, double>;

// Timing of the run, over all its resumed parts.
struct RunClock {
    double wall_seconds = 0;
    double particle_steps = 0;  // sum over steps of the particles stepped
    double stepping_seconds = 0;  // wall seconds inside the time steps: the run without its outputs and fill samples
};

// What every process holds together: the particles (melt, walls and the inlet set) and the
// memory of their fields, cell grids and neighbour lists.
struct RunTotals {
    double particles = 0, wall_particles = 0, bytes = 0;
};

// The figures on every process of a distributed run, from reductions (collective): sim is
// this process's part, the melt's nearest distances read the ghost copies of its neighbours'.
template <int D>
Figures run_figures(const Case& c, Simulation<D>& sim, const RunTotals& totals, const RunClock& clock,
                    const std::optional<Cavity<D>>& cavity, const FillMonitor<D>* fill, ValidationProbe<D>* probe,
                    const AcrossProcesses<D>& across);

// summary.json: the case's name, source and dimension, the version and the figures.
void write_summary(const std::filesystem::path& path, const Case& c, const Figures& figures);

}  // namespace sphcast
