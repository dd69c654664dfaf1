#include "sphcast/analysis/thermal_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphcast/analysis/particle_bins.hpp"
#include "sphcast/exec/parallel_for.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {
namespace {

constexpr double never = std::numeric_limits<double>::infinity();

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? never : v[v.size() / 2];
}

}  // namespace

template <int D>
ThermalMap<D>::ThermalMap(const OccupancyGrid<D>& grid, const ThermalMapOptions& o, std::optional<Vec<D, double>> gate)
    : grid_(grid), o_(o), fill_temperature_(grid.cell_count(), none), freeze_time_(grid.cell_count(), never),
      cold_shut_(grid.cell_count(), none) {
    if (!gate) return;
    for (const auto& cell : gate_cells(grid, *gate)) gate_cells_.push_back(cell.first);
}

template <int D>
void ThermalMap<D>::sample(double time, const std::vector<std::uint8_t>& before, const Particles<D>& p, double h) {
    const MetalParticles<D> metal = metal_particles(p, fields());
    sample(time, before, grid_.cell_sums(ParticleBins<D>(grid_.layout(), 2 * h, metal.x, metal.volume, metal.values), h));
}

template <int D>
void ThermalMap<D>::sample(double time, const std::vector<std::uint8_t>& before, std::span<const std::int64_t> sums) {
    const std::vector<std::size_t>& cells = grid_.cavity_list();
    if (sums.size() != cells.size() * sums_per_cell)
        throw std::logic_error("thermal map: " + std::to_string(sums.size()) + " sums for " + std::to_string(cells.size()) +
                               " cavity cells (the fluid fraction, then " + std::to_string(fields().size()) + " fields each)");
    const std::size_t n = grid_.cell_count();
    std::vector<double> temperature(n, none), solid(n, none);
    for_each_particle_balanced(cells.size(), [&](std::size_t k) {
        const std::size_t c = cells[k];
        const std::int64_t* at = &sums[k * sums_per_cell];
        if (!grid_.metal(c) || !(at[0] > 0)) return;
        temperature[c] = shepard_average(at, 0);
        solid[c] = shepard_average(at, 1);
        if (grid_.fill_time(c) == time && std::isnan(fill_temperature_[c])) fill_temperature_[c] = temperature[c];
        if (solid[c] >= o_.rigid_fraction && freeze_time_[c] == never) freeze_time_[c] = time;
    });
    if (!gate_cells_.empty() && gate_freeze_ == never) {
        double sum = 0;
        bool all_metal = true;
        for (std::size_t c : gate_cells_) {
            all_metal = all_metal && !std::isnan(solid[c]);
            if (all_metal) sum += solid[c];
        }
        if (all_metal && sum / gate_cells_.size() >= o_.rigid_fraction) gate_freeze_ = time;
    }
    find_meetings(time, before, temperature);
}

// Fronts are the components of the metal before this sample (of at least min_front_cells);
// the cells filled since are claimed by the front they grew from, in breadth-first order from
// the old cells; where cells claimed by two fronts touch, those fronts met.
template <int D>
void ThermalMap<D>::find_meetings(double time, const std::vector<std::uint8_t>& before, const std::vector<double>& temperature) {
    const GridLayout<D>& g = grid_.layout();
    const std::size_t n = grid_.cell_count();
    std::vector<char> old_metal(n);
    for (std::size_t c = 0; c < n; ++c) old_metal[c] = grid_.cavity(c) && before[c];
    std::vector<std::size_t> sizes;
    const std::vector<std::int32_t> front = face_components(g, old_metal, sizes);
    std::vector<std::int32_t> claim(n, -1);
    std::vector<std::size_t> queue;
    for (std::size_t c = 0; c < n; ++c)
        if (front[c] >= 0 && sizes[std::size_t(front[c])] >= o_.min_front_cells) { claim[c] = front[c]; queue.push_back(c); }
    if (queue.empty()) return;
    auto fresh = [&](std::size_t c) { return grid_.metal(c) && !old_metal[c]; };
    for (std::size_t k = 0; k < queue.size(); ++k)
        for_each_face_neighbour(g, queue[k], [&](std::size_t m) {
            if (fresh(m) && claim[m] < 0) { claim[m] = claim[queue[k]]; queue.push_back(m); }
        });
    // Cells (new or old) of front a touching a cell of front b, a != b, one of them new.
    std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> touching;
    for (std::size_t c = 0; c < n; ++c) {
        if (!fresh(c) || claim[c] < 0) continue;
        for_each_face_neighbour(g, c, [&](std::size_t m) {
            if (claim[m] < 0 || claim[m] == claim[c]) return;
            touching[{std::min(claim[c], claim[m]), std::max(claim[c], claim[m])}].push_back(c);
            if (old_metal[m]) touching[{std::min(claim[c], claim[m]), std::max(claim[c], claim[m])}].push_back(m);
        });
    }
    for (auto& [pair, cells] : touching) {
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
        FrontMeeting<D> m;
        m.time = time;
        double ta = 0, tb = 0;
        std::size_t na = 0, nb = 0;
        for (std::size_t c : cells) {
            m.centroid += grid_.centre(c);
            if (std::isnan(temperature[c])) continue;
            if (claim[c] == pair.first) { ta += temperature[c]; ++na; }
            else { tb += temperature[c]; ++nb; }
        }
        m.cells = cells.size();
        m.centroid = m.centroid * (1.0 / double(cells.size()));
        if (na == 0 || nb == 0) continue;
        m.front_a = ta / double(na);
        m.front_b = tb / double(nb);
        for (std::size_t c : cells)
            if (std::isnan(cold_shut_[c]) || m.colder() < cold_shut_[c]) cold_shut_[c] = m.colder();
        meetings_.push_back(m);
    }
}

template <int D>
std::vector<Misrun<D>> ThermalMap<D>::misruns() const {
    const GridLayout<D>& g = grid_.layout();
    const std::size_t n = grid_.cell_count();
    std::vector<char> empty(n);
    for (std::size_t c = 0; c < n; ++c) empty[c] = grid_.cavity(c) && !grid_.metal(c);
    std::vector<std::size_t> sizes;
    const std::vector<std::int32_t> label = face_components(g, empty, sizes);
    struct Region {
        Misrun<D> m;
        std::size_t border = 0;
        std::vector<double> frozen;  // freeze times of the frozen metal cells on its border
    };
    std::vector<Region> regions(sizes.size());
    for (std::size_t c = 0; c < n; ++c) {
        if (label[c] < 0) continue;
        Region& r = regions[std::size_t(label[c])];
        ++r.m.cells;
        r.m.centroid += grid_.centre(c);
        for_each_face_neighbour(g, c, [&](std::size_t m) {
            if (!grid_.metal(m)) return;
            ++r.border;
            if (freeze_time_[m] != never) r.frozen.push_back(freeze_time_[m]);
        });
    }
    std::vector<Misrun<D>> out;
    for (Region& r : regions) {
        if (r.m.cells < o_.min_front_cells || r.border == 0 || 2 * r.frozen.size() < r.border) continue;
        r.m.measure = double(r.m.cells) * g.cell_measure();
        r.m.centroid = r.m.centroid * (1.0 / double(r.m.cells));
        r.m.freeze_time = median(r.frozen);
        out.push_back(r.m);
    }
    return out;
}

template <int D>
void ThermalMap<D>::add_figures(std::map<std::string, double>& f) const {
    double lowest = none;
    std::size_t cavity = 0, liquid = 0;
    for (std::size_t c = 0; c < grid_.cell_count(); ++c) {
        if (!grid_.cavity(c)) continue;
        ++cavity;
        const double t = fill_temperature_[c];
        if (std::isnan(t)) continue;
        if (std::isnan(lowest) || t < lowest) lowest = t;
        liquid += t >= o_.liquidus;
    }
    f["lowest_fill_temperature"] = lowest;
    f["filled_above_liquidus"] = double(liquid) / double(cavity);
    f["cold_shuts"] = double(meetings_.size());
    const FrontMeeting<D>* coldest = nullptr;
    for (const FrontMeeting<D>& m : meetings_)
        if (!coldest || m.colder() < coldest->colder()) coldest = &m;
    f["coldest_meeting_temperature"] = coldest ? coldest->colder() : none;
    f["coldest_meeting_time"] = coldest ? coldest->time : -1;
    for (int a = 0; a < D; ++a) f[std::string("coldest_meeting_") + "xyz"[a]] = coldest ? coldest->centroid[a] : none;
    const std::vector<Misrun<D>> runs = misruns();
    double measure = 0;
    const Misrun<D>* largest = nullptr;
    for (const Misrun<D>& m : runs) {
        measure += m.measure;
        if (!largest || m.measure > largest->measure) largest = &m;
    }
    f["misruns"] = double(runs.size());
    f["misrun_measure"] = measure;
    f["misrun_freeze_time"] = largest ? largest->freeze_time : -1;
    for (int a = 0; a < D; ++a) f[std::string("misrun_") + "xyz"[a]] = largest ? largest->centroid[a] : none;
    f["gate_freeze_time"] = gate_freeze_ == never ? -1 : gate_freeze_;
}

template class ThermalMap<2>;
template class ThermalMap<3>;

}  // namespace sphcast
