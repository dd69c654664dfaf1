#include "sphcast/analysis/occupancy.hpp"
#include "sphcast/analysis/particle_bins.hpp"

#include "sphcast/exec/parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {
namespace {

// Cell counts of a whole number of cells reaching box_max; the tolerance keeps a box that
// is an exact multiple of the cell size (up to rounding) from gaining a sliver of a cell.
template <int D>
GridLayout<D> covering_layout(const Vec<D, double>& box_min, const Vec<D, double>& box_max, double cell_size) {
    if (!(cell_size > 0)) throw InputError("occupancy grid: cell size must be > 0, got " + std::to_string(cell_size));
    GridLayout<D> g;
    g.origin = box_min;
    g.size = cell_size;
    for (int a = 0; a < D; ++a) {
        const double cells = (box_max[a] - box_min[a]) / cell_size;
        if (!(cells > 0)) throw InputError("occupancy grid: box max must exceed box min on axis " + std::to_string(a));
        g.counts[a] = static_cast<int>(std::ceil(cells - 1e-9));
    }
    return g;
}

// Cell offsets within the kernel support and the weight cell_size^D W(|offset|) of a full cell there.
template <int D>
struct Stencil {
    std::vector<typename GridLayout<D>::Index> offset;
    std::vector<double> weight;
};

template <int D>
Stencil<D> full_cell_stencil(const GridLayout<D>& g, double h) {
    const CubicSplineKernel<D> w(static_cast<real>(h));
    const int reach = static_cast<int>(std::ceil(2 * h / g.size));
    Stencil<D> s;
    typename GridLayout<D>::Index o{};
    o.fill(-reach);
    while (true) {
        double r2 = 0;
        for (int a = 0; a < D; ++a) r2 += (o[a] * g.size) * (o[a] * g.size);
        const double weight = g.cell_measure() * w.value(static_cast<real>(std::sqrt(r2)));
        if (weight > 0) {
            s.offset.push_back(o);
            s.weight.push_back(weight);
        }
        int a = 0;
        while (a < D && ++o[a] > reach) o[a++] = -reach;
        if (a == D) break;
    }
    return s;
}

}  // namespace

template <int D>
OccupancyGrid<D>::OccupancyGrid(const Point& box_min, const Point& box_max, double cell_size, const Inside& inside)
    : layout_(covering_layout<D>(box_min, box_max, cell_size)) {
    const std::size_t n = layout_.cell_count();
    cavity_.assign(n, 0);
    metal_.assign(n, 0);
    fill_time_.assign(n, never_filled);
    for (std::size_t c = 0; c < n; ++c) {
        cavity_[c] = inside(centre(c)) ? 1 : 0;
        if (cavity_[c]) cavity_list_.push_back(c);
    }
    if (cavity_list_.empty()) throw InputError("occupancy grid: no cell centre lies inside the cavity");
}

template <int D>
void OccupancyGrid<D>::update_full_fraction(double h) {
    if (h == full_h_) return;
    const Stencil<D> s = full_cell_stencil(layout_, h);
    full_fraction_.assign(cavity_list_.size(), 0.0);
    for_each_particle(cavity_list_.size(), [&](std::size_t k) {
        const auto home = layout_.coords(cavity_list_[k]);
        double sum = 0;
        for (std::size_t q = 0; q < s.offset.size(); ++q) {
            auto c = home;
            for (int a = 0; a < D; ++a) c[a] += s.offset[q][a];
            if (layout_.contains(c) && cavity_[layout_.flat(c)]) sum += s.weight[q];
        }
        full_fraction_[k] = sum;
    });
    full_h_ = h;
}

template <int D>
void OccupancyGrid<D>::sample(double time, const std::vector<Vec<D>>& positions, const std::vector<real>& volumes,
                              double h) {
    if (volumes.size() != positions.size())
        throw InputError("occupancy sample: " + std::to_string(volumes.size()) + " volumes for " +
                         std::to_string(positions.size()) + " positions");
    sample(time, ParticleBins<D>(layout_, 2 * h, positions, volumes), h);
}

template <int D>
void OccupancyGrid<D>::sample(double time, const ParticleBins<D>& bins, double h) {
    sample(time, cell_sums(bins, h), h);
}

template <int D>
std::vector<std::int64_t> OccupancyGrid<D>::cell_sums(const ParticleBins<D>& bins, double h) const {
    if (!(h > 0)) throw InputError("occupancy sample: smoothing length must be > 0, got " + std::to_string(h));
    const CubicSplineKernel<D> w(static_cast<real>(h));
    const std::size_t stride = 1 + bins.values();
    std::vector<std::int64_t> s(cavity_list_.size() * stride);
    for_each_particle_balanced(cavity_list_.size(), [&](std::size_t k) { bins.fixed_sums(centre(cavity_list_[k]), w, &s[k * stride]); });
    return s;
}

template <int D>
void OccupancyGrid<D>::sample(double time, std::span<const std::int64_t> cell_sums, double h) {
    if (!(h > 0)) throw InputError("occupancy sample: smoothing length must be > 0, got " + std::to_string(h));
    const std::size_t stride = cell_sums.size() / cavity_list_.size();
    if (stride == 0 || cell_sums.size() != stride * cavity_list_.size())
        throw InputError("occupancy sample: " + std::to_string(cell_sums.size()) + " sums for " +
                         std::to_string(cavity_list_.size()) + " cavity cells");
    update_full_fraction(h);
    const auto fraction = [&](std::size_t k) { return double(cell_sums[k * stride]) * fraction_unit; };  // of cell k's volume
    for_each_particle(cavity_list_.size(), [&](std::size_t k) {
        const std::size_t c = cavity_list_[k];
        const bool full = fraction(k) >= metal_threshold * full_fraction_[k];
        metal_[c] = full ? 1 : 0;
        if (full && time < fill_time_[c]) fill_time_[c] = time;
    });
    metal_count_ = 0;
    for (std::size_t c : cavity_list_) metal_count_ += metal_[c];
    double volume = 0;  // in cavity_list_ order, so the same sum on any thread count
    for (std::size_t k = 0; k < cavity_list_.size(); ++k) {
        if (full_fraction_[k] > 0) volume += std::min(fraction(k) / full_fraction_[k], 1.0);
    }
    metal_volume_ = volume / double(cavity_list_.size());
}

template <int D>
void OccupancyGrid<D>::sample(double time, const Particles<D>& p, double h) {
    const MetalParticles<D> metal = metal_particles(p);
    sample(time, metal.x, metal.volume, h);
}

template <int D>
LastToFill<D> OccupancyGrid<D>::last_to_fill(double fraction) const {
    if (!(fraction > 0 && fraction <= 1))
        throw InputError("last to fill: fraction must be in (0, 1], got " + std::to_string(fraction));
    std::vector<double> times;
    times.reserve(cavity_list_.size());
    for (std::size_t c : cavity_list_) times.push_back(fill_time_[c]);
    const std::size_t want = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::ceil(fraction * times.size() - 1e-9)), 1, times.size());
    std::nth_element(times.begin(), times.begin() + (want - 1), times.end(), std::greater<>());
    const double cutoff = times[want - 1];

    LastToFill<D> out;
    out.first_time = never_filled;
    out.last_time = cutoff;
    for (std::size_t c : cavity_list_) {
        const double t = fill_time_[c];
        if (t < cutoff) continue;
        ++out.cells;
        out.centroid += centre(c);
        out.first_time = std::min(out.first_time, t);
        out.last_time = std::max(out.last_time, t);
        out.never_filled_cells += (t == never_filled);
    }
    out.centroid *= 1.0 / out.cells;
    out.measure = out.cells * layout_.cell_measure();
    return out;
}

template <int D>
void OccupancyGrid<D>::restore(std::vector<std::uint8_t> metal, std::vector<double> fill_times) {
    if (metal.size() != cell_count() || fill_times.size() != cell_count())
        throw InputError("occupancy state of " + std::to_string(metal.size()) + " cells does not fit a grid of " +
                         std::to_string(cell_count()) + " cells");
    metal_ = std::move(metal);
    fill_time_ = std::move(fill_times);
    metal_count_ = 0;
    for (std::size_t c : cavity_list_) metal_count_ += metal_[c];
}

template <int D>
std::vector<std::pair<std::size_t, double>> gate_cells(const OccupancyGrid<D>& grid, const Vec<D, double>& gate) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t c : grid.cavity_list()) nearest = std::min(nearest, norm(grid.centre(c) - gate));
    std::vector<std::pair<std::size_t, double>> cells;
    for (std::size_t c : grid.cavity_list()) {
        const double d = norm(grid.centre(c) - gate);
        if (d <= nearest + 2 * grid.layout().size) cells.emplace_back(c, d);
    }
    return cells;
}

template class OccupancyGrid<2>;
template class OccupancyGrid<3>;
template std::vector<std::pair<std::size_t, double>> gate_cells<2>(const OccupancyGrid<2>&, const Vec<2, double>&);
template std::vector<std::pair<std::size_t, double>> gate_cells<3>(const OccupancyGrid<3>&, const Vec<3, double>&);

}  // namespace sphcast
