#pragma once
// What a run writes at each output time: a row of series.csv; with files, the VTU snapshot
// indexed by particles.pvd and the picture; and the four sheet snapshots that make
// snapshots.png at the end. Its history travels in the checkpoint, so a resumed run appends
// to the same files.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/case/case.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/output/pvd.hpp"
#include "sphcast/pictures/plot_frame.hpp"
#include "sphcast/run/fill_monitor.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {

template <int D>
class RunOutputs {
public:
    // write_files false: the series is kept in memory only (tests, benchmarks).
    RunOutputs(const Case& c, const std::filesystem::path& dir, bool write_files, const std::optional<Cavity<D>>& cavity);

    // The figures of a snapshot's series row that add up over the processes (sums, counts).
    struct Sums {
        FieldSums fluid;
        double particles;
        double outflow_mass;
    };
    // This process's part of them for the fluid (its ghost copies left out).
    FieldSums fluid_sums(const Particles<D>& own) const;
    // What write() draws or writes of every particle (a picture, a whole .vtu), which a
    // distributed run gathers on process 0 for a snapshot; nothing when its row is all.
    std::optional<GatherSelection> particles_needed() const;
    // The snapshot of the state after the latest step: sim, the run's clock, density figures
    // and inlet (process 0's simulation in a distributed run); sums, its figures over every
    // process; whole, every particle with the fields particles_needed() names; fill, the fill
    // monitor if any, sampled for this time, whose voids it records.
    void write(const Simulation<D>& sim, const Sums& sums, const Particles<D>* whole, FillMonitor<D>* fill);
    // snapshots.png from the sheet's snapshots.
    void write_sheet() const;

    // A distributed run's snapshots in pieces (output.vtu_pieces): from now on every process
    // calls write_piece with its own simulation at each output, before process 0's write,
    // which then writes the .pvtu listing the `processes` pieces instead of one .vtu.
    void write_in_pieces(int rank, int processes) {
        rank_ = rank;
        pieces_ = processes;
    }
    // This process's particles (not its ghost copies of others'; the inlet set, which every
    // process holds, on process 0) as particles/particles_N_pK.vtu; nothing unless
    // write_in_pieces was called.
    void write_piece(const Simulation<D>& own);

    const CsvTable& series() const { return series_; }

    template <class A>
    void archive(A& a) {
        a(snapshots_);
        if (!a.outputs) return;
        archive_rows(a, series_);
        a(pvd_);
        std::uint64_t shots = sheet_.size();
        a(shots);
        if constexpr (A::loading) sheet_.assign(shots, PlotFrame{});
        for (PlotFrame& f : sheet_) {
            a(f.discs);
            a(f.disc_radius);
            a(f.shade);
            a(f.depth);
            a(f.walls);
            a(f.wall_radius);
            a(f.outlines);
            a(f.value_label);
            a(f.title);
        }
    }

private:
    bool is_sheet_time(double t) const;
    static std::filesystem::path piece_name(std::size_t snapshot, int rank);
    double mass_scale() const { return D == 2 ? c_.geometry_file.thickness : 1.0; }

    const Case& c_;
    std::filesystem::path dir_;
    bool write_files_;
    const std::optional<Cavity<D>>& cavity_;
    CsvTable series_;
    PvdIndex pvd_;
    std::vector<PlotFrame> sheet_;  // the sheet's snapshots as drawn (the colour range and map are the defaults)
    std::size_t snapshots_ = 0;
    int rank_ = 0, pieces_ = 0;  // pieces_ > 0: the VTU snapshots come in that many pieces
};

}  // namespace sphcast
