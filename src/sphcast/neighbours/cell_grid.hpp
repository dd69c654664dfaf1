#pragma once
// Cell linked-list neighbour search (Sec. 4.2) in its sorted form, for one particle group:
// the group is counting-sorted by cell, and by id within a cell, so a cell's particles are
// contiguous and so are the cells of a row along x, and a particle's neighbours come in an
// order that does not depend on the group's history or on how a decomposition split it. A query hands out, for a point, the runs of particles that may lie
// within one support of it: at most 3 rows in 2D and 9 in 3D, each one contiguous range, cells
// whose nearest point is beyond the support left out. The loop layer tests the distances a
// SIMD pack at a time. Periodic axes wrap the cells and shift the pair vector.
//
// CellGrid is this project's neighbour search: the passes only call build, for_each_range,
// cell_of, cells_near, cells_holding and dilate.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/core/particle_group.hpp"
#include "sphcast/core/vec.hpp"
#include "sphcast/neighbours/halo.hpp"

namespace sphcast {

template <int D>
struct Domain {
    std::array<bool, D> periodic{};
    Vec<D, double> min{};  // used on periodic axes only
    Vec<D, double> max{};

    double length(int a) const { return max[a] - min[a]; }
    bool any_periodic() const {
        for (int a = 0; a < D; ++a) if (periodic[a]) return true;
        return false;
    }
};

// Puts the coordinates of the first n points on periodic axes back into [min, max).
template <int D>
void wrap_periodic(const Domain<D>& domain, const VectorRef<D>& x, std::size_t n) {
    for (int a = 0; a < D; ++a) {
        if (!domain.periodic[a]) continue;
        const real lo = real(domain.min[a]), len = real(domain.length(a));
        float* c = x.c[a];
        for (std::size_t i = 0; i < n; ++i) {
            if (c[i] < lo) c[i] += len;
            else if (c[i] >= lo + len) c[i] -= len;
        }
    }
}

template <int D>
class CellGrid {
public:
    // Wraps periodic coordinates, lays cells of one support over the group's particles (on the
    // lattice of the whole decomposed group, where one is given), sorts the group's kept fields
    // by cell and id and builds the cell starts. `order`, where given, receives the sort's
    // permutation (new index k holds old particle order[k]; empty when nothing moved).
    void build(ParticleGroup& g, real support, const Domain<D>& domain, const CellLattice<D>* lattice = nullptr,
               std::vector<std::uint32_t>* order = nullptr) {
        support2_ = support * support;
        domain_ = domain;
        VectorRef<D> x = vector_field<D>(g, "position");
        const std::size_t n = g.size();
        wrap_periodic(domain_, x, n);
        layout(x, n, support, lattice);
        sort_by_cell(g, x, n, order);
    }

    // Calls f(begin, end, shift) for each run [begin, end) of this group's particles that may
    // lie within the support of point x (a superset: the caller tests the distance of
    // x - x_j + shift), in a fixed order, so results do not depend on the thread count.
    template <typename F>
    void for_each_range(const Vec<D>& x, F&& f) const {
        if (empty_) return;
        // A point a support or more outside the particles' box has no neighbour here (on an
        // open axis; a periodic axis wraps).
        for (int a = 0; a < D; ++a)
            if (!domain_.periodic[a] && (x[a] < lo_[a] - support_ || x[a] > hi_[a] + support_)) return;
        const std::array<int, D> ci = cell_coords(x);
        // Squared distances from x to its own cell's lower and upper faces: a cell whose
        // nearest point is beyond the support holds no neighbour.
        std::array<real, D> below{}, above{};
        for (int a = 0; a < D; ++a) {
            const real lower = origin_[a] + real(ci[a] + offset_[a]) * cell_size_[a];
            below[a] = std::max(real(0), x[a] - lower);
            above[a] = std::max(real(0), lower + cell_size_[a] - x[a]);
            below[a] *= below[a];
            above[a] *= above[a];
        }
        const real reach = support2_ * real(1.0001);  // rounding never drops a neighbour
        std::array<int, D> off{};
        for (int a = 1; a < D; ++a) off[a] = -1;
        while (true) {
            visit_row(ci, off, below, above, reach, f);
            int a = 1;
            while (a < D && ++off[a] > 1) off[a++] = -1;
            if (a == D) return;
        }
    }

    // Calls f(j, x - x_j (shifted), r2) for every particle j of this group (positions x_j)
    // within the support of point x: a scalar loop for set-up and analysis, not the passes.
    template <typename F>
    void for_each_neighbour(const VectorRef<D>& positions, const Vec<D>& x, F&& f) const {
        for_each_range(x, [&](std::uint32_t b, std::uint32_t e, const Vec<D>& shift) {
            const Vec<D> xs = x + shift;
            for (std::uint32_t j = b; j < e; ++j) {
                const Vec<D> x_ij = xs - positions[j];
                const real r2 = norm2(x_ij);
                if (r2 < support2_) f(std::size_t(j), x_ij, r2);
            }
        });
    }

    // The cell holding point x (outside the grid: the nearest cell).
    std::size_t cell_of(const Vec<D>& x) const { return linear(cell_coords(x)); }

    // One flag per cell of this grid: whether the cell or one next to it holds one of the
    // points x[0..n) (another group's positions); false means no such point within a support.
    std::vector<char> cells_near(const VectorRef<D>& x, std::size_t n) const {
        std::vector<char> holds(cell_count(), 0);
        if (holds.empty()) return holds;
        for (std::size_t i = 0; i < n; ++i) holds[cell_of(x[i])] = 1;
        return dilate(holds);
    }

    // One flag per cell: whether the cell holds a particle i of this group with flag[i] set.
    std::vector<char> cells_holding(const std::vector<char>& flag) const {
        std::vector<char> out(cell_count(), 0);
        for (std::size_t c = 0; c < out.size(); ++c)
            for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1] && !out[c]; ++k) out[c] = flag[k];
        return out;
    }

    // Flags grown by one cell in every direction.
    std::vector<char> dilate(const std::vector<char>& flag) const {
        std::vector<char> out(cell_count(), 0);
        for (std::size_t c = 0; c < out.size(); ++c) {
            if (!flag[c]) continue;
            const std::array<int, D> cc = coords_of(c);
            std::array<int, D> off{};
            off.fill(-1);
            while (true) {
                std::array<int, D> b{};
                bool inside = true;
                for (int a = 0; a < D; ++a) {
                    b[a] = cc[a] + off[a];
                    if (domain_.periodic[a]) b[a] = (b[a] + n_[a]) % n_[a];
                    else inside = inside && b[a] >= 0 && b[a] < n_[a];
                }
                if (inside) out[linear(b)] = 1;
                int a = 0;
                while (a < D && ++off[a] > 1) off[a++] = -1;
                if (a == D) break;
            }
        }
        return out;
    }

    std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
    std::size_t bytes() const { return cell_start_.capacity() * sizeof(std::uint32_t); }
    real support() const { return std::sqrt(support2_); }

private:
    void layout(const VectorRef<D>& x, std::size_t n, real support, const CellLattice<D>* lattice) {
        const CellLattice<D> own = lattice_of(x, n);
        const Vec<D> lo = own.lo, hi = own.hi;
        lo_ = lo;
        hi_ = hi;
        empty_ = n == 0;
        support_ = support;
        // The lattice's box and count: this group's own, or the whole decomposed group's.
        const Vec<D> glo = lattice ? lattice->lo : lo, ghi = lattice ? lattice->hi : hi;
        const std::size_t count = lattice ? lattice->count : n;
        // Far-flung particles must not blow up the cell count: grow the cells instead
        // (larger cells stay correct, only slower).
        const double max_cells = 8.0 * double(count) + 1024.0;
        real size = support;
        for (int attempt = 0; attempt < 64; ++attempt) {
            double cells = 1;
            for (int a = 0; a < D; ++a) cells *= cells_along(a, glo, ghi, size);
            if (cells <= max_cells) break;
            size *= real(1.25);
        }
        for (int a = 0; a < D; ++a) {
            lattice_n_[a] = cells_along(a, glo, ghi, size);
            offset_[a] = 0;
            n_[a] = lattice_n_[a];
            if (domain_.periodic[a]) {
                if (n_[a] < 3)
                    throw InputError("periodic axis " + std::to_string(a) +
                                     " is shorter than 3 kernel supports; make the domain longer");
                origin_[a] = real(domain_.min[a]);
                cell_size_[a] = real(domain_.length(a) / n_[a]);
            } else {
                origin_[a] = glo[a];
                cell_size_[a] = size;
            }
            inv_cell_[a] = 1 / cell_size_[a];
        }
        // This group's part of the lattice: the cells from its lowest to its highest particle.
        if (lattice && !empty_) {
            const std::array<int, D> first = lattice_coords(lo), last = lattice_coords(hi);
            for (int a = 0; a < D; ++a) {
                if (domain_.periodic[a]) continue;
                offset_[a] = first[a];
                n_[a] = last[a] - first[a] + 1;
            }
        }
    }

    int cells_along(int a, const Vec<D>& lo, const Vec<D>& hi, real size) const {
        if (domain_.periodic[a]) return int(std::floor(domain_.length(a) / size));
        return int(std::floor((hi[a] - lo[a]) / size)) + 1;
    }

    // A point's cell on the whole lattice, and on this grid's part of it (points outside
    // clamp to the nearest cell).
    std::array<int, D> lattice_coords(const Vec<D>& x) const {
        std::array<int, D> c{};
        for (int a = 0; a < D; ++a) {
            const real s = (x[a] - origin_[a]) * inv_cell_[a];  // NaN and far points clamp too
            c[a] = s >= real(lattice_n_[a]) ? lattice_n_[a] - 1 : (s > 0 ? int(s) : 0);
        }
        return c;
    }
    std::array<int, D> cell_coords(const Vec<D>& x) const {
        std::array<int, D> c = lattice_coords(x);
        for (int a = 0; a < D; ++a) c[a] = std::clamp(c[a] - offset_[a], 0, n_[a] - 1);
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

    // Counting sort by cell, then by id within each cell (a few particles, nearly in order
    // already): the new index k holds the old particle order[k].
    void sort_by_cell(ParticleGroup& g, const VectorRef<D>& x, std::size_t n, std::vector<std::uint32_t>* order_out) {
        if (order_out) order_out->clear();
        std::size_t cells = 1;
        for (int a = 0; a < D; ++a) cells *= std::size_t(n_[a]);
        cell_start_.assign(cells + 1, 0);
        std::vector<std::uint32_t> cell(n);
        for (std::size_t i = 0; i < n; ++i) {
            cell[i] = std::uint32_t(cell_of(x[i]));
            ++cell_start_[cell[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
        const std::uint32_t* id = g.has("id") ? integer_field<std::uint32_t>(g, "id") : nullptr;
        bool sorted = true;
        for (std::size_t i = 1; i < n && sorted; ++i)
            sorted = cell[i - 1] < cell[i] || (cell[i - 1] == cell[i] && (!id || id[i - 1] < id[i]));
        if (sorted) return;  // walls after their first sort, or a group at rest
        std::vector<std::uint32_t> order(n);
        {
            std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
            for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = std::uint32_t(i);
        }
        cell = {};
        if (id)
            for (std::size_t c = 0; c < cells; ++c) {
                std::uint32_t* b = order.data() + cell_start_[c];
                std::uint32_t* e = order.data() + cell_start_[c + 1];
                if (e - b > 32) { std::sort(b, e, [&](std::uint32_t p, std::uint32_t q) { return id[p] < id[q]; }); continue; }
                for (std::uint32_t* k = b + 1; k < e; ++k)
                    for (std::uint32_t* m = k; m > b && id[m[-1]] > id[m[0]]; --m) std::swap(m[-1], m[0]);
            }
        g.permute(order);
        if (order_out) *order_out = std::move(order);
    }

    // One row of cells along x at offsets off[1..D) from cell ci: the run of cells from ci[0] - 1
    // to ci[0] + 1 that may hold neighbours, as one range (or two where a periodic x wraps).
    template <typename F>
    void visit_row(const std::array<int, D>& ci, const std::array<int, D>& off, const std::array<real, D>& below,
                   const std::array<real, D>& above, real reach, F& f) const {
        std::array<int, D> c{};
        Vec<D> shift{};
        real gap = 0;
        for (int a = 1; a < D; ++a) {
            gap += off[a] < 0 ? below[a] : (off[a] > 0 ? above[a] : real(0));
            c[a] = ci[a] + off[a];
            if (domain_.periodic[a]) {
                const real len = real(domain_.length(a));
                if (c[a] < 0) { c[a] += n_[a]; shift[a] = len; }
                else if (c[a] >= n_[a]) { c[a] -= n_[a]; shift[a] = -len; }
            } else if (c[a] < 0 || c[a] >= n_[a]) {
                return;
            }
        }
        if (gap > reach) return;
        const int lo = gap + below[0] > reach ? ci[0] : ci[0] - 1;
        const int hi = gap + above[0] > reach ? ci[0] : ci[0] + 1;
        auto run = [&](int from, int to, real dx) {  // cells from..to of this row, x shifted by dx
            c[0] = from;
            const std::size_t first = linear(c);
            const std::uint32_t b = cell_start_[first], e = cell_start_[first + std::size_t(to - from) + 1];
            if (b == e) return;
            Vec<D> s = shift;
            s[0] = dx;
            f(b, e, s);
        };
        if (!domain_.periodic[0]) {
            run(std::max(lo, 0), std::min(hi, n_[0] - 1), 0);
            return;
        }
        const real len = real(domain_.length(0));
        if (lo < 0) run(n_[0] - 1, n_[0] - 1, len);
        run(std::max(lo, 0), std::min(hi, n_[0] - 1), 0);
        if (hi >= n_[0]) run(0, 0, -len);
    }

    Domain<D> domain_{};
    real support2_ = 0, support_ = 0;
    Vec<D> lo_{}, hi_{};  // the box of the group's particles
    bool empty_ = true;
    std::array<int, D> n_{};           // cells of this grid along each axis
    std::array<int, D> lattice_n_{};   // cells of the whole lattice (the same as n_ in a serial run)
    std::array<int, D> offset_{};      // this grid's first cell on the lattice
    Vec<D> origin_{};                  // the lattice's lower corner
    std::array<real, D> cell_size_{};
    std::array<real, D> inv_cell_{};
    std::vector<std::uint32_t> cell_start_;  // cell starts, one past the end last
};

// A group of the positions of g's particles [begin, end) alone, for a grid over particles that
// must keep their order (CellGrid::build sorts the group it is built over; its `order` then
// maps the copy back: copy k is particle begin + order[k] of g, or begin + k when empty).
template <int D>
ParticleGroup positions_of(const ParticleGroup& g, std::size_t begin, std::size_t end) {
    ParticleGroup pts(g.name() + " positions");
    pts.declare({"position", FieldType::f32, D, FieldRole::property, false, ""});
    pts.resize(end - begin);
    const VectorRef<D> from = vector_field<D>(g, "position"), x = vector_field<D>(pts, "position");
    for (std::size_t k = 0; k < pts.size(); ++k) x.set(k, from[begin + k]);
    return pts;
}

}  // namespace sphcast
