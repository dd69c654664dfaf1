#include "sphcast/run/fill_monitor.hpp"

#include <cmath>

#include "sphcast/core/error.hpp"
#include "sphcast/output/csv_io.hpp"
#include "sphcast/pictures/particle_pictures.hpp"
#include "sphcast/pictures/png.hpp"
#include "sphcast/output/vti.hpp"
#include "sphcast/output/voids_csv.hpp"

namespace sphcast {

template <int D>
FillMonitor<D>::FillMonitor(const Case& c, const Cavity<D>& cavity)
    : c_(c), cavity_(cavity), grid_(cavity.min, cavity.max, c.fill.cell_ratio * c.spacing, cavity.inside),
      interval_(c.fill.interval > 0 ? c.fill.interval : 0.1 * c.output_interval), voids_(voids_table<D>()) {}

template <int D>
void FillMonitor<D>::maybe_sample(double time, const Particles<D>& p, bool force) {
    if (!force && time < next_) return;
    grid_.sample(time, p, c_.h());
    last_sample_ = time;
    next_ = time + interval_;
    const double full = c_.fill.stop_fraction > 0 ? c_.fill.stop_fraction : 0.99;
    if (time_full_ < 0 && grid_.fill_fraction() >= full) time_full_ = time;
}

template <int D>
void FillMonitor<D>::record_voids(double time) {
    add_void_rows<D>(voids_, time, grid_.voids());
}

template <int D>
void FillMonitor<D>::write(const std::filesystem::path& dir, bool pictures, int picture_width) const {
    write_voids_csv(dir / "voids.csv", voids_);
    write_vti(dir / "fill.vti", grid_, last_sample_);
    if (!pictures) return;
    PictureOptions o;
    o.width_px = picture_width;
    if constexpr (D == 2) {
        write_grid_png(dir / "fill_time.png", fill_time_image(grid_, cavity_.outlines, "fill time (dark grey: not filled)"), o);
    } else {
        // The cavity cells as depth-sorted discs coloured by fill time, seen like the snapshots.
        std::vector<Vec<3, double>> centres;
        std::vector<double> times;
        for (std::size_t k = 0; k < grid_.cell_count(); ++k)
            if (grid_.cavity(k) && std::isfinite(grid_.fill_time(k))) {
                centres.push_back(grid_.centre(k));
                times.push_back(1e3 * grid_.fill_time(k));
            }
        const OrthoView view = ortho_view(c_.view_direction, c_.view_up);
        PlotFrame f = projected_frame(view, centres, times);
        f.outlines = project_polylines(view, cavity_.outlines);
        f.disc_radius = 0.5 * grid_.layout().size;
        f.value_label = "fill time [ms]";
        f.title = "fill time (filled cells; unfilled cells left out)";
        write_frame_png(dir / "fill_time.png", f, o);
    }
}

template <int D>
void FillMonitor<D>::add_figures(std::map<std::string, double>& f) const {
    f["fill_fraction"] = grid_.fill_fraction();
    f["cavity_measure"] = grid_.cavity_measure();
    f["cavity_cells"] = double(grid_.cavity_cells());
    f["fill_time"] = time_full_;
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
}

template class FillMonitor<2>;
template class FillMonitor<3>;

}  // namespace sphcast
