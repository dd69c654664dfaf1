#include "sphcast/analysis/voids.hpp"

#include <stdexcept>
#include <string>

namespace sphcast {
namespace {

constexpr std::int32_t unlabelled = -1;

// One pocket while it is being flooded: sums in cell-index units, turned into a Void at the end.
template <int D>
struct Pocket {
    std::size_t cells = 0;
    Vec<D, double> centre_sum{};
    typename GridLayout<D>::Index lo{}, hi{};
    std::size_t metal_faces = 0, wall_faces = 0;
    bool vented = false;
};

template <int D>
class Flood {
public:
    Flood(const GridLayout<D>& layout, const std::vector<std::uint8_t>& cavity, const std::vector<std::uint8_t>& metal)
        : g_(layout), cavity_(cavity), metal_(metal), label_(layout.cell_count(), unlabelled) {}

    bool empty_cavity(std::size_t c) const { return cavity_[c] && !metal_[c]; }
    std::int32_t label(std::size_t c) const { return label_[c]; }

    // Labels every empty cavity cell reachable from seed with the next label.
    Pocket<D> fill_from(std::size_t seed) {
        const auto id = static_cast<std::int32_t>(count_++);
        Pocket<D> pocket;
        pocket.lo = pocket.hi = g_.coords(seed);
        label_[seed] = id;
        stack_.assign(1, seed);
        while (!stack_.empty()) {
            const std::size_t c = stack_.back();
            stack_.pop_back();
            take(pocket, g_.coords(c), id);
        }
        return pocket;
    }

private:
    // Adds cell x to the pocket and classifies its faces: metal, wall, or more pocket.
    void take(Pocket<D>& pocket, const typename GridLayout<D>::Index& x, std::int32_t id) {
        ++pocket.cells;
        pocket.centre_sum += g_.centre(x);
        for (int a = 0; a < D; ++a) {
            if (x[a] < pocket.lo[a]) pocket.lo[a] = x[a];
            if (x[a] > pocket.hi[a]) pocket.hi[a] = x[a];
            for (int step : {-1, 1}) {
                auto y = x;
                y[a] += step;
                classify_face(pocket, y, id);
            }
        }
    }

    void classify_face(Pocket<D>& pocket, const typename GridLayout<D>::Index& y, std::int32_t id) {
        if (!g_.contains(y)) { ++pocket.wall_faces; return; }
        const std::size_t n = g_.flat(y);
        if (!cavity_[n]) ++pocket.wall_faces;
        else if (metal_[n]) ++pocket.metal_faces;
        else if (label_[n] == unlabelled) {
            label_[n] = id;
            stack_.push_back(n);
        }
    }

    const GridLayout<D>& g_;
    const std::vector<std::uint8_t>& cavity_;
    const std::vector<std::uint8_t>& metal_;
    std::vector<std::int32_t> label_;
    std::vector<std::size_t> stack_;
    std::size_t count_ = 0;
};

template <int D>
Void<D> finished(const GridLayout<D>& g, const Pocket<D>& p, int id) {
    Void<D> v;
    v.id = id;
    v.cells = p.cells;
    v.measure = p.cells * g.cell_measure();
    v.centroid = p.centre_sum * (1.0 / p.cells);
    v.box_min = g.centre(p.lo);
    v.box_max = g.centre(p.hi);
    for (int a = 0; a < D; ++a) {
        v.box_min[a] -= 0.5 * g.size;
        v.box_max[a] += 0.5 * g.size;
    }
    const std::size_t faces = p.metal_faces + p.wall_faces;
    v.metal_fraction = faces > 0 ? double(p.metal_faces) / faces : 0.0;
    v.vented = p.vented;
    return v;
}

template <int D>
void check_size(const GridLayout<D>& g, const std::vector<std::uint8_t>& flags, const char* name) {
    if (flags.size() != g.cell_count())
        throw std::invalid_argument(std::string("find_voids: '") + name + "' has " + std::to_string(flags.size()) +
                                    " entries for " + std::to_string(g.cell_count()) + " cells");
}

}  // namespace

template <int D>
std::vector<Void<D>> find_voids(const GridLayout<D>& layout, const std::vector<std::uint8_t>& cavity,
                                const std::vector<std::uint8_t>& metal, const std::vector<Vec<D, double>>& vents,
                                std::size_t min_cells) {
    check_size(layout, cavity, "cavity");
    check_size(layout, metal, "metal");
    Flood<D> flood(layout, cavity, metal);
    std::vector<Pocket<D>> pockets;
    for (std::size_t c = 0; c < layout.cell_count(); ++c)
        if (flood.empty_cavity(c) && flood.label(c) == unlabelled) pockets.push_back(flood.fill_from(c));

    for (const Vec<D, double>& vent : vents) {
        const auto cell = layout.cell_of(vent);
        if (!layout.contains(cell)) continue;
        const std::int32_t l = flood.label(layout.flat(cell));
        if (l != unlabelled) pockets[static_cast<std::size_t>(l)].vented = true;
    }

    std::vector<Void<D>> out;
    for (const Pocket<D>& p : pockets)
        if (p.cells >= min_cells) out.push_back(finished(layout, p, static_cast<int>(out.size())));
    return out;
}

template std::vector<Void<2>> find_voids<2>(const GridLayout<2>&, const std::vector<std::uint8_t>&,
                                            const std::vector<std::uint8_t>&, const std::vector<Vec<2, double>>&,
                                            std::size_t);
template std::vector<Void<3>> find_voids<3>(const GridLayout<3>&, const std::vector<std::uint8_t>&,
                                            const std::vector<std::uint8_t>&, const std::vector<Vec<3, double>>&,
                                            std::size_t);

}  // namespace sphcast
