#pragma once
// Pressure sensors: the pressure of the melt at fixed points, as a sensor there reads it, every
// step. Each reading is the Shepard interpolation
//   p(x) = sum_j p_j V_j W(x - x_j) / sum_j V_j W(x - x_j),  V_j = m_j / rho_j,
// over the fluid within a kernel support of x; NaN where no fluid is within reach. The probes
// run as a model (solver/model.hpp), so they read the pressures and the neighbour search of
// the step's time t.
#include <cmath>
#include <limits>
#include <vector>

#include "sphcast/physics/kernel.hpp"
#include "sphcast/solver/model.hpp"

namespace sphcast {

template <int D, class Kernel>
double probe_pressure(const ParticleGroup& fluid, const CellGrid<D>& grid, const Kernel& kernel, const Vec<D>& x) {
    const VectorRef<D> pos = vector_field<D>(fluid, "position");
    const float *p = fluid.scalar_data("pressure"), *m = fluid.scalar_data("mass"), *rho = fluid.scalar_data("density");
    double sum = 0, weight = 0;
    grid.for_each_neighbour(pos, x, [&](std::size_t j, const Vec<D>&, real r2) {
        const double w = kernel.value(std::sqrt(r2)) * double(m[j] / rho[j]);
        sum += w * p[j];
        weight += w;
    });
    return weight > 0 ? sum / weight : std::numeric_limits<double>::quiet_NaN();
}

template <int D>
class PressureProbes final : public Model<D> {
public:
    // h: the smoothing length of the interpolation (the run's).
    PressureProbes(std::vector<Vec<D>> points, real h) : points_(std::move(points)), kernel_(h) {}

    void declare_fields(Particles<D>&) const override {}

    double rates(Particles<D>& p, const Neighbours<D>& n, double time, std::size_t) override {
        std::vector<double> values;
        for (const Vec<D>& x : points_) values.push_back(probe_pressure<D>(p.fluid, n.fluid, kernel_, x));
        if (n.halo) {
            std::vector<double> at;
            for (const Vec<D>& x : points_)
                for (int a = 0; a < D; ++a) at.push_back(x[a]);
            n.halo->from_owners(D, at, values);
        }
        std::vector<double> row{time};
        row.insert(row.end(), values.begin(), values.end());
        rows_.push_back(std::move(row));
        return std::numeric_limits<double>::infinity();
    }

    // One row per step: its time, then each probe's pressure [Pa].
    const std::vector<std::vector<double>>& rows() const { return rows_; }
    template <class A> void archive(A& a) { a(rows_); }

private:
    std::vector<Vec<D>> points_;
    CubicSplineKernel<D> kernel_;
    std::vector<std::vector<double>> rows_;
};

}  // namespace sphcast
