#pragma once
// Particles binned for gathers at fixed points (cell centres of the analysis grids): the
// fluid fraction sum_j V_j W there, and Shepard averages of particle quantities.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "sphcast/analysis/grid_layout.hpp"
#include "sphcast/core/particles.hpp"
#include "sphcast/core/vec.hpp"
#include "sphcast/physics/kernel.hpp"

namespace sphcast {

// The unit of the fluid fraction in ParticleBins::fixed_sums: a term V_j W stays below 1 (about 0.3 in 2D at h = 1.3 dp), so
// an int64 holds any cell's sum with 2^15 to spare, to about 4e-15.
inline constexpr double fraction_unit = 0x1p-48;
// The unit of the sum of a value q in ParticleBins::fixed_sums: with |q| below
// 2^12 (temperatures in degC, fractions) and the kernel weights summing to about 1, a sum stays
// below 2^53; each term is rounded to 1e-12.
inline constexpr double value_unit = 0x1p-40;

// The Shepard average of value m from the sums at one point: NaN where no particle reaches it.
inline double shepard_average(const std::int64_t* sums, std::size_t m) {
    return sums[0] > 0 ? (double(sums[1 + m]) * value_unit) / (double(sums[0]) * fraction_unit)
                       : std::numeric_limits<double>::quiet_NaN();
}

// Particles binned by a counting sort into cells at least one kernel support wide, kept in
// particle order within each bin, so a gather visits them in a fixed order.
template <int D>
class ParticleBins {
public:
    using Point = Vec<D, double>;

    // values: any number of per-particle quantities, each as long as x, averaged by average_at.
    ParticleBins(const GridLayout<D>& cells, double support, const std::vector<Vec<D>>& x,
                 const std::vector<real>& volume, const std::vector<std::vector<real>>& values = {})
        : support2_(support * support), q_(values.size()) {
        bins_.size = std::max(support, cells.size);
        for (int a = 0; a < D; ++a) {
            // One bin of margin on each side: particles beyond it cannot reach a cell centre.
            bins_.origin[a] = cells.origin[a] - bins_.size;
            bins_.counts[a] = static_cast<int>(std::ceil(cells.counts[a] * cells.size / bins_.size)) + 2;
        }
        sort(x, volume, values);
    }

    // The 1 + values() sums at x over the particles within its support, in fixed point: out[0]
    // = sum_j V_j W(x - x_j), the fluid fraction (units fraction_unit), and out[1 + m] =
    // sum_j V_j W q_m,j (units value_unit), so that value m's Shepard average is
    // shepard_average(out, m). Integer sums do not depend on their order: the parts that
    // several processes sum from their own particles add up to one process's sums, bit for bit.
    void fixed_sums(const Point& x, const CubicSplineKernel<D>& w, std::int64_t* out) const {
        const auto home = bins_.cell_of(x);
        std::fill(out, out + 1 + q_.size(), std::int64_t(0));
        for_each_neighbour_bin(home, [&](std::size_t b) {
            for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
                const double r2 = norm2(x_[k] - x);
                if (!(r2 < support2_)) continue;
                const double vw = v_[k] * w.value(static_cast<real>(std::sqrt(r2)));
                out[0] += std::llround(vw / fraction_unit);
                for (std::size_t m = 0; m < q_.size(); ++m) out[1 + m] += std::llround(vw * q_[m][k] / value_unit);
            }
        });
    }
    std::size_t values() const { return q_.size(); }

private:
    void sort(const std::vector<Vec<D>>& x, const std::vector<real>& volume, const std::vector<std::vector<real>>& values) {
        std::vector<std::size_t> bin(x.size(), none);
        start_.assign(bins_.cell_count() + 1, 0);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const auto c = bins_.cell_of(widened(x[i]));
            if (!bins_.contains(c)) continue;
            bin[i] = bins_.flat(c);
            ++start_[bin[i] + 1];
        }
        for (std::size_t b = 0; b < bins_.cell_count(); ++b) start_[b + 1] += start_[b];
        std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
        x_.resize(start_.back());
        v_.resize(start_.back());
        for (auto& q : q_) q.resize(start_.back());
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (bin[i] == none) continue;
            const std::size_t k = next[bin[i]]++;
            x_[k] = widened(x[i]);
            v_[k] = volume[i];
            for (std::size_t m = 0; m < q_.size(); ++m) q_[m][k] = values[m][i];
        }
    }

    // Calls f(flat bin) for the 3^D bins around home that exist, in a fixed order.
    template <typename F>
    void for_each_neighbour_bin(const typename GridLayout<D>::Index& home, F&& f) const {
        int n = 1;
        for (int a = 0; a < D; ++a) n *= 3;
        for (int k = 0; k < n; ++k) {
            auto c = home;
            for (int a = 0, r = k; a < D; ++a, r /= 3) c[a] += r % 3 - 1;
            if (bins_.contains(c)) f(bins_.flat(c));
        }
    }

    static Point widened(const Vec<D>& x) {
        Point p;
        for (int a = 0; a < D; ++a) p[a] = x[a];
        return p;
    }

    static constexpr std::size_t none = static_cast<std::size_t>(-1);
    GridLayout<D> bins_;
    double support2_;
    std::vector<std::size_t> start_;  // bin b holds entries [start_[b], start_[b + 1])
    std::vector<Point> x_;
    std::vector<double> v_;
    std::vector<std::vector<double>> q_;
};

// The particles that carry metal (the melt, then the inlet set unless left out), each group in
// id order, so a sum over them does not depend on the order a run holds them in (a distributed
// run gathers them by process): positions, volumes m / rho and the named fields (zero where a
// group has none).
template <int D>
struct MetalParticles {
    std::vector<Vec<D>> x;
    std::vector<real> volume;
    std::vector<std::vector<real>> values;
};

template <int D>
MetalParticles<D> metal_particles(const Particles<D>& p, const std::vector<std::string>& fields = {}, bool with_inlet = true) {
    MetalParticles<D> out;
    out.values.resize(fields.size());
    for (const ParticleGroup* g : {&p.fluid, &p.inlet}) {
        if (g == &p.inlet && !with_inlet) continue;
        const std::uint32_t* id = integer_field<std::uint32_t>(*g, "id");
        std::vector<std::size_t> order(g->size());
        std::iota(order.begin(), order.end(), std::size_t(0));
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
        const float* mass = g->scalar_data("mass");
        const float* density = g->scalar_data("density");
        std::vector<const float*> q;
        for (const std::string& f : fields) q.push_back(g->has(f) ? g->scalar_data(f) : nullptr);
        for (std::size_t i : order) {
            out.x.push_back(vector_at<D>(*g, "position", i));
            out.volume.push_back(mass[i] / density[i]);
            for (std::size_t k = 0; k < q.size(); ++k) out.values[k].push_back(q[k] ? q[k][i] : real(0));
        }
    }
    return out;
}

}  // namespace sphcast
