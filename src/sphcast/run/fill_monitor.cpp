#include "sphcast/run/fill_monitor.hpp"

#include <cmath>
#include <string>

#include "sphcast/analysis/particle_bins.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/csv_io.hpp"
#include "sphcast/pictures/particle_pictures.hpp"
#include "sphcast/pictures/png.hpp"
#include "sphcast/output/vti.hpp"
#include "sphcast/output/voids_csv.hpp"
#include "sphcast/output/cold_shuts_csv.hpp"

namespace sphcast {

template <int D>
FillMonitor<D>::FillMonitor(const Case& c, const Cavity<D>& cavity, std::optional<Vec<D, double>> gate)
    : c_(c), cavity_(cavity), grid_(cavity.min, cavity.max, c.fill.cell_ratio * c.spacing, cavity.inside),
      interval_(c.fill.interval > 0 ? c.fill.interval : 0.1 * c.output_interval), voids_(voids_table<D>()) {
    if (gate) flow_.emplace(grid_, *gate);
    if (!c.thermal.enabled) return;
    // Fronts smaller than two kernel supports' worth of cells are spray, not fronts.
    const double support_cells = 2 * c.h() / grid_.layout().size;
    ThermalMapOptions o{c.thermal.liquidus, c.thermal.rigid_fraction, std::size_t(std::ceil(2 * std::pow(support_cells, D)))};
    thermal_.emplace(grid_, o, gate);
}

template <int D>
void FillMonitor<D>::maybe_sample(double time, const Particles<D>& p, bool force) {
    if (!force && time < next_) return;
    sample_parts(time, part_sums(p, true), true);
}

template <int D>
std::vector<std::int64_t> FillMonitor<D>::part_sums(const Particles<D>& p, bool with_inlet) const {
    const MetalParticles<D> metal =
        metal_particles(p, thermal_ ? ThermalMap<D>::fields() : std::vector<std::string>{}, with_inlet);
    return grid_.cell_sums(ParticleBins<D>(grid_.layout(), 2 * c_.h(), metal.x, metal.volume, metal.values), c_.h());
}

template <int D>
void FillMonitor<D>::sample_parts(double time, const std::vector<std::int64_t>& sums, bool force) {
    if (!force && time < next_) return;
    const std::vector<std::uint8_t> before = thermal_ ? grid_.metal_flags() : std::vector<std::uint8_t>{};
    grid_.sample(time, sums, c_.h());
    if (thermal_) thermal_->sample(time, before, sums);
    sampled(time);
}

template <int D>
void FillMonitor<D>::sampled(double time) {
    if (flow_) front_ = flow_->reach(grid_);
    last_sample_ = time;
    next_ = time + interval_;
    const double full = c_.fill.stop_fraction > 0 ? c_.fill.stop_fraction : 0.99;
    if (time_full_ < 0 && grid_.fill_fraction() >= full) time_full_ = time;
}

template <int D>
void FillMonitor<D>::record_voids(double time) {
    add_void_rows<D>(voids_, time, grid_.voids());
}

// A value per cavity cell as a picture: the grid in 2D; in 3D the cells as depth-sorted discs,
// seen like the snapshots (cells without a value left out).
template <int D>
void FillMonitor<D>::write_cell_picture(const std::filesystem::path& file, const std::vector<double>& values,
                                        const std::string& label, const std::string& title, int picture_width) const {
    PictureOptions o;
    o.width_px = picture_width;
    if constexpr (D == 2) {
        write_grid_png(file, cell_value_image(grid_, values, cavity_.outlines, label, title + " (dark grey: not filled)"), o);
    } else {
        std::vector<Vec<3, double>> centres;
        std::vector<double> shown;
        for (std::size_t k = 0; k < grid_.cell_count(); ++k)
            if (grid_.cavity(k) && std::isfinite(values[k])) {
                centres.push_back(grid_.centre(k));
                shown.push_back(values[k]);
            }
        const OrthoView view = ortho_view(c_.view_direction, c_.view_up);
        PlotFrame f = projected_frame(view, centres, shown);
        f.outlines = project_polylines(view, cavity_.outlines);
        f.disc_radius = 0.5 * grid_.layout().size;
        f.value_label = label;
        f.title = title + " (filled cells; unfilled cells left out)";
        write_frame_png(file, f, o);
    }
}

template <int D>
void FillMonitor<D>::write(const std::filesystem::path& dir, bool pictures, int picture_width) const {
    write_voids_csv(dir / "voids.csv", voids_);
    std::vector<CellField> extra;
    if (thermal_) {
        write_cold_shuts_csv<D>(dir / "cold_shuts.csv", thermal_->meetings(), c_.thermal.liquidus);
        std::vector<double> freeze = thermal_->freeze_times();
        for (double& t : freeze) t = std::isfinite(t) ? t : -1;
        extra = {{"temperature_at_fill", thermal_->temperature_at_fill()},
                 {"freeze_time", freeze},
                 {"cold_shut_temperature", thermal_->cold_shut_temperatures()}};
    }
    write_vti(dir / "fill.vti", grid_, last_sample_, extra);
    if (!pictures) return;
    std::vector<double> ms(grid_.cell_count());
    for (std::size_t k = 0; k < ms.size(); ++k) ms[k] = std::isfinite(grid_.fill_time(k)) ? 1e3 * grid_.fill_time(k) : std::nan("");
    write_cell_picture(dir / "fill_time.png", ms, "fill time [ms]", "fill time", picture_width);
    if (thermal_)
        write_cell_picture(dir / "temperature_at_fill.png", thermal_->temperature_at_fill(), "temperature at fill [degC]",
                           "metal temperature when each cell filled", picture_width);
}

template <int D>
void FillMonitor<D>::add_figures(std::map<std::string, double>& f) const {
    f["fill_fraction"] = grid_.fill_fraction();
    f["metal_volume_fraction"] = grid_.metal_volume_fraction();
    f["cavity_measure"] = grid_.cavity_measure();
    f["cavity_cells"] = double(grid_.cavity_cells());
    f["fill_time"] = time_full_;
    if (flow_) {
        f["front_distance"] = front_;
        f["flow_path_length"] = flow_->length();
    }
    const LastToFill<D> last = grid_.last_to_fill();
    for (int a = 0; a < D; ++a) f[std::string("last_to_fill_") + "xyz"[a]] = last.centroid[a];
    f["last_to_fill_measure"] = last.measure;
    std::size_t trapped = 0;
    double trapped_measure = 0;
    for (const auto& v : grid_.voids()) {
        if (!v.trapped()) continue;
        ++trapped;
        trapped_measure += v.measure;
    }
    f["trapped_voids"] = double(trapped);
    f["trapped_measure"] = trapped_measure;
    if (thermal_) thermal_->add_figures(f);
}

template class FillMonitor<2>;
template class FillMonitor<3>;

}  // namespace sphcast
