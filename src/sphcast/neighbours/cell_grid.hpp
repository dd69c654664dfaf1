#pragma once
// Cell linked-list neighbour search (Sec. 4.2) in its sorted form: particles are
// counting-sorted by cell every step, so a cell's particles are contiguous and
// neighbour search is O(N). Within a cell the fluid comes first, so that the wall passes,
// which need only the fluid around a wall particle, skip the (often far more) walls.
// Periodic axes wrap cells and shift the pair vector.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/core/vec.hpp"
#include "sphcast/particles/particle_set.hpp"

namespace sphcast {

template <int D>
struct Domain {
    std::array<bool, D> periodic{};
    Vec<D, double> min{};  // used on periodic axes only
    Vec<D, double> max{};

    double length(int a) const { return max[a] - min[a]; }
};

template <int D>
class CellGrid {
public:
    // Wraps periodic coordinates, sorts all particle fields by cell and builds the cell starts.
    void build(ParticleSet<D>& p, real support, const Domain<D>& domain) {
        support2_ = support * support;
        domain_ = domain;
        wrap_periodic(p);
        layout(p, support);
        sort_by_cell(p);
        std::vector<char> holds_fluid(cell_count());
        for (std::size_t c = 0; c < holds_fluid.size(); ++c) holds_fluid[c] = has_fluid(c);
        fluid_near_cell_ = cells_near(holds_fluid);
    }

    // Calls f(j, x_ij, r2) for every particle j within the support of particle i (i itself
    // included, with x_ij = 0), in a fixed order: results do not depend on the thread count.
    template <typename F>
    void for_each_neighbour(const ParticleSet<D>& p, std::size_t i, F&& f) const {
        visit_stencil(p, i, false, f);
    }

    // The same for the fluid neighbours only (Kind::fluid), in the same order.
    template <typename F>
    void for_each_fluid_neighbour(const ParticleSet<D>& p, std::size_t i, F&& f) const {
        visit_stencil(p, i, true, f);
    }

    // Whether any fluid particle lies in particle i's cell or the next ones: false means no
    // fluid within a kernel support, so walls far from the fluid can skip their passes.
    bool fluid_near(const ParticleSet<D>& p, std::size_t i) const { return fluid_near_cell_[cell_of(p, i)] != 0; }

    // The cell holding particle i.
    std::size_t cell_of(const ParticleSet<D>& p, std::size_t i) const { return linear(cell_coords(p.position[i])); }

    // One flag per cell: whether the cell holds a particle i with particle_flag[i] set.
    std::vector<char> cells_holding(const std::vector<char>& particle_flag) const {
        std::vector<char> out(cell_count(), 0);
        for (std::size_t c = 0; c < out.size(); ++c)
            for (std::uint32_t k = cell_start_[2 * c]; k < cell_start_[2 * c + 2] && !out[c]; ++k) out[c] = particle_flag[k];
        return out;
    }

    // One flag per cell: whether the cell or one next to it has its cell_flag set. Computed
    // once per pass, so that each particle's test is a single look-up.
    std::vector<char> cells_near(const std::vector<char>& cell_flag) const {
        std::vector<char> out(cell_count(), 0);
        for (std::size_t c = 0; c < out.size(); ++c)
            if (cell_flag[c]) for_each_stencil_cell(coords_of(c), [&](std::size_t b, const std::array<int, D>&, const Vec<D>&) { out[b] = 1; });
        return out;
    }

    std::size_t cell_count() const { return cell_start_.empty() ? 0 : (cell_start_.size() - 1) / 2; }
    std::size_t bytes() const { return cell_start_.capacity() * sizeof(std::uint32_t) + fluid_near_cell_.capacity(); }

private:
    void wrap_periodic(ParticleSet<D>& p) const {
        for (int a = 0; a < D; ++a) {
            if (!domain_.periodic[a]) continue;
            const real lo = real(domain_.min[a]), len = real(domain_.length(a));
            for (auto& x : p.position) {
                if (x[a] < lo) x[a] += len;
                else if (x[a] >= lo + len) x[a] -= len;
            }
        }
    }

    void layout(const ParticleSet<D>& p, real support) {
        Vec<D> lo, hi;
        for (int a = 0; a < D; ++a) { lo[a] = std::numeric_limits<real>::max(); hi[a] = -lo[a]; }
        for (const auto& x : p.position)
            for (int a = 0; a < D; ++a) { lo[a] = std::min(lo[a], x[a]); hi[a] = std::max(hi[a], x[a]); }
        if (p.size() == 0) lo = hi = Vec<D>{};  // an empty set still gets a (one-cell) grid
        // Far-flung particles must not blow up the cell count: grow the cells instead
        // (larger cells stay correct, only slower).
        const double max_cells = 8.0 * double(p.size()) + 1024.0;
        real size = support;
        for (int attempt = 0; attempt < 64; ++attempt) {
            double cells = 1;
            for (int a = 0; a < D; ++a) cells *= cells_along(a, lo, hi, size);
            if (cells <= max_cells) break;
            size *= real(1.25);
        }
        for (int a = 0; a < D; ++a) {
            n_[a] = cells_along(a, lo, hi, size);
            if (domain_.periodic[a]) {
                if (n_[a] < 3)
                    throw InputError("periodic axis " + std::to_string(a) +
                                     " is shorter than 3 kernel supports; make the domain longer");
                origin_[a] = real(domain_.min[a]);
                cell_size_[a] = real(domain_.length(a) / n_[a]);
            } else {
                origin_[a] = lo[a];
                cell_size_[a] = size;
            }
            inv_cell_[a] = 1 / cell_size_[a];
        }
    }

    int cells_along(int a, const Vec<D>& lo, const Vec<D>& hi, real size) const {
        if (domain_.periodic[a]) return int(std::floor(domain_.length(a) / size));
        return int(std::floor((hi[a] - lo[a]) / size)) + 1;
    }

    std::array<int, D> cell_coords(const Vec<D>& x) const {
        std::array<int, D> c{};
        for (int a = 0; a < D; ++a)
            c[a] = std::clamp(int((x[a] - origin_[a]) * inv_cell_[a]), 0, n_[a] - 1);
        return c;
    }

    std::size_t linear(const std::array<int, D>& c) const {
        std::size_t idx = 0;
        for (int a = D - 1; a >= 0; --a) idx = idx * std::size_t(n_[a]) + std::size_t(c[a]);
        return idx;
    }

    std::array<int, D> coords_of(std::size_t idx) const {
        std::array<int, D> c{};
        for (int a = 0; a < D; ++a) { c[a] = int(idx % std::size_t(n_[a])); idx /= std::size_t(n_[a]); }
        return c;
    }

    // Bucket 2c holds cell c's fluid, bucket 2c + 1 the rest of the cell.
    std::size_t bucket(const ParticleSet<D>& p, std::size_t i) const {
        return 2 * linear(cell_coords(p.position[i])) + (is_fluid(p.kind[i]) ? 0 : 1);
    }
    bool has_fluid(std::size_t cell) const { return cell_start_[2 * cell + 1] > cell_start_[2 * cell]; }

    // Stable counting sort by bucket: the new index k holds the old particle order[k]. The
    // permutation and the sorted copy of each field live only during the sort.
    void sort_by_cell(ParticleSet<D>& p) {
        std::size_t buckets = 2;
        for (int a = 0; a < D; ++a) buckets *= std::size_t(n_[a]);
        cell_start_.assign(buckets + 1, 0);
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i) ++cell_start_[bucket(p, i) + 1];
        for (std::size_t b = 0; b < buckets; ++b) cell_start_[b + 1] += cell_start_[b];
        std::vector<std::uint32_t> order(n);
        std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) order[fill[bucket(p, i)]++] = std::uint32_t(i);
        p.for_each_field([&](auto& field) { permute(field, order); });
    }

    template <typename T>
    static void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
        std::vector<T> sorted(field.size());
        for (std::size_t k = 0; k < field.size(); ++k) sorted[k] = field[order[k]];
        field.swap(sorted);
    }

    // Calls f(cell, offset, shift) for each existing cell of the 3^D block around cell ci, in a
    // fixed order; on periodic axes the block wraps and `shift` is added to pair vectors.
    template <typename F>
    void for_each_stencil_cell(const std::array<int, D>& ci, F&& f) const {
        std::array<int, D> off{};
        for (int a = 0; a < D; ++a) off[a] = -1;
        while (true) {
            std::array<int, D> c{};
            Vec<D> shift{};
            bool inside = true;
            for (int a = 0; a < D; ++a) {
                c[a] = ci[a] + off[a];
                if (domain_.periodic[a]) {
                    const real len = real(domain_.length(a));
                    if (c[a] < 0) { c[a] += n_[a]; shift[a] = len; }
                    else if (c[a] >= n_[a]) { c[a] -= n_[a]; shift[a] = -len; }
                } else {
                    inside = inside && c[a] >= 0 && c[a] < n_[a];
                }
            }
            if (inside) f(linear(c), off, shift);
            int a = 0;
            while (a < D && ++off[a] > 1) off[a++] = -1;
            if (a == D) return;
        }
    }

    template <typename F>
    void visit_stencil(const ParticleSet<D>& p, std::size_t i, bool fluid_only, F& f) const {
        const Vec<D> xi = p.position[i];
        const std::array<int, D> ci = cell_coords(xi);
        // Squared distances from x_i to its own cell's lower and upper faces: a neighbour cell
        // whose nearest point is beyond the support holds no neighbour and is skipped (about
        // a quarter of the 27 cells in 3D when cells are one support wide).
        std::array<real, D> below{}, above{};
        for (int a = 0; a < D; ++a) {
            const real lower = origin_[a] + real(ci[a]) * cell_size_[a];
            below[a] = std::max(real(0), xi[a] - lower);
            above[a] = std::max(real(0), lower + cell_size_[a] - xi[a]);
            below[a] *= below[a];
            above[a] *= above[a];
        }
        const real skip_beyond = support2_ * real(1.0001);  // rounding never drops a neighbour
        for_each_stencil_cell(ci, [&](std::size_t cell, const std::array<int, D>& off, const Vec<D>& shift) {
            real gap2 = 0;
            for (int a = 0; a < D; ++a) gap2 += off[a] < 0 ? below[a] : (off[a] > 0 ? above[a] : real(0));
            if (gap2 > skip_beyond) return;
            const std::uint32_t end = cell_start_[2 * cell + (fluid_only ? 1 : 2)];
            for (std::uint32_t j = cell_start_[2 * cell]; j < end; ++j) {
                Vec<D> x_ij = xi - p.position[j];
                x_ij += shift;
                const real r2 = norm2(x_ij);
                if (r2 < support2_) f(std::size_t(j), x_ij, r2);
            }
        });
    }

    Domain<D> domain_{};
    real support2_ = 0;
    std::array<int, D> n_{};
    Vec<D> origin_{};
    std::array<real, D> cell_size_{};
    std::array<real, D> inv_cell_{};
    std::vector<std::uint32_t> cell_start_;  // bucket starts (see bucket()), one past the end last
    std::vector<char> fluid_near_cell_;      // per cell: fluid in it or a cell next to it
};

}  // namespace sphcast
