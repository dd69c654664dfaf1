#include "sphcast/run/run_outputs.hpp"

#include <cmath>
#include <cstdio>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/pictures/particle_pictures.hpp"
#include "sphcast/pictures/png.hpp"
#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/vtu.hpp"

namespace sphcast {
namespace {

std::vector<std::string> series_columns(const Case& c) {
    std::vector<std::string> cols{"time", "dt", "step", "particles", "fluid_particles", "total_mass",
                                  "kinetic_energy", "potential_energy", "total_energy", "max_density_deviation",
                                  "max_speed"};
    if (c.inlet.active()) for (const char* k : {"injected_mass", "outflow_mass", "fluid_mass_balance"}) cols.push_back(k);
    if (!c.geometry_file.file.empty() && c.fill.enabled) for (const char* k : {"fill_fraction", "metal_volume_fraction"}) cols.push_back(k);
    if (!c.geometry_file.file.empty() && c.fill.enabled && c.inlet.active()) cols.push_back("front_distance");
    return cols;
}

template <int D>
Vec<D, double> gravity_of(const Case& c) {
    Vec<D, double> g;
    for (int a = 0; a < D; ++a) g[a] = c.gravity[a];
    return g;
}

}  // namespace

template <int D>
RunOutputs<D>::RunOutputs(const Case& c, const std::filesystem::path& dir, bool write_files,
                          const std::optional<Cavity<D>>& cavity)
    : c_(c), dir_(dir), write_files_(write_files), cavity_(cavity), series_(series_columns(c)) {}

template <int D>
std::optional<GatherSelection> RunOutputs<D>::particles_needed() const {
    if (c_.write_vtu && pieces_ == 0) return GatherSelection::everything();
    if (c_.write_png && cavity_) return picture_selection<D>(picture_field_of(c_.picture_field));
    return std::nullopt;
}

template <int D>
FieldSums RunOutputs<D>::fluid_sums(const Particles<D>& own) const {
    return field_sums<D>(own.fluid, c_.density, gravity_of<D>(c_));
}

template <int D>
void RunOutputs<D>::write(const Simulation<D>& sim, const Sums& sums, const Particles<D>* whole, FillMonitor<D>* fill) {
    const FieldStats<D> s = sums.fluid.template stats<D>();
    const double k = mass_scale();  // 2D runs hold masses per unit thickness
    std::vector<double> row{sim.time(), sim.last_dt(), double(sim.steps()), sums.particles, double(s.fluid_count),
                            k * s.total_mass, k * s.kinetic_energy, k * s.potential_energy,
                            k * (s.kinetic_energy + s.potential_energy), sim.density_deviation(), s.max_speed};
    if (sim.inlet()) {
        const double injected = sim.inlet()->injected_mass();
        row.insert(row.end(), {k * injected, k * sums.outflow_mass, k * (injected - s.total_mass - sums.outflow_mass)});
    }
    double fill_fraction = -1;
    if (fill) {
        fill->record_voids(sim.time());
        fill_fraction = fill->fill_fraction();
        row.insert(row.end(), {fill_fraction, fill->metal_volume_fraction()});
        if (fill->has_gate()) row.push_back(fill->front_distance());
    }
    series_.add_row(row);
    if (!write_files_) return;
    series_.write(dir_ / "series.csv");
    char name[64];
    if (particles_needed() && !whole) throw RunError("RunOutputs::write: the snapshot's particles are missing");
    if (c_.write_png && cavity_) {
        const Particles<D>& p = *whole;
        const std::string title = snapshot_title(sim.time(), fill_fraction);
        const PlotFrame frame = particle_frame<D>(p, picture_field_of(c_.picture_field), c_.spacing, cavity_->outlines, title,
                                                  ortho_view(c_.view_direction, c_.view_up));
        std::snprintf(name, sizeof name, "pictures/frame_%06zu.png", snapshots_);
        PictureOptions o;
        o.width_px = c_.picture_width;
        write_frame_png(dir_ / name, frame, o);
        if (is_sheet_time(sim.time())) sheet_.push_back(frame);
    }
    if (c_.write_vtu) {
        if (pieces_ > 0) {
            std::vector<std::string> pieces;
            for (int k = 0; k < pieces_; ++k) pieces.push_back(piece_name(snapshots_, k).filename().string());
            std::snprintf(name, sizeof name, "particles/particles_%06zu.pvtu", snapshots_);
            write_file_atomic(dir_ / name, pvtu_document(sim.particles(), pieces));
        } else {
            std::snprintf(name, sizeof name, "particles/particles_%06zu.vtu", snapshots_);
            write_vtu(dir_ / name, *whole, sim.time());
        }
        pvd_.add(sim.time(), name);
        pvd_.write(dir_ / "particles.pvd");
    }
    ++snapshots_;
}

template <int D>
void RunOutputs<D>::write_piece(const Simulation<D>& own) {
    if (pieces_ == 0) return;
    if (c_.write_vtu) write_vtu(dir_ / piece_name(snapshots_, rank_), own.particles(), own.time(), rank_ == 0);
    if (rank_ != 0) ++snapshots_;  // process 0 counts the snapshot in write()
}

template <int D>
std::filesystem::path RunOutputs<D>::piece_name(std::size_t snapshot, int rank) {
    char name[80];
    std::snprintf(name, sizeof name, "particles/particles_%06zu_p%d.vtu", snapshot, rank);
    return name;
}

template <int D>
bool RunOutputs<D>::is_sheet_time(double t) const {
    const auto& times = c_.sheet_times.empty() ? c_.output_times : c_.sheet_times;
    for (std::size_t i = 0; i < times.size() && i < 4; ++i)
        if (std::abs(t - times[i]) <= 1e-9 * std::max(1.0, std::abs(t))) return true;
    return false;
}

// The paper's four snapshot times side by side (its Table 1 and Fig. 4).
template <int D>
void RunOutputs<D>::write_sheet() const {
    if (sheet_.empty() || !write_files_) return;
    PictureOptions o;
    o.width_px = c_.picture_width;
    o.heading = c_.name + ": " + c_.picture_field;
    write_sheet_png(dir_ / "snapshots.png", sheet_, 2, o);
}

template class RunOutputs<2>;
template class RunOutputs<3>;

}  // namespace sphcast
