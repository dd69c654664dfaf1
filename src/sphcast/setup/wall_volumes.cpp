#include "sphcast/setup/wall_volumes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sphcast/neighbours/cell_grid.hpp"

namespace sphcast {

template <int D>
double lattice_wall_kernel_sum(const CubicSplineKernel<D>& kernel, double dp, int rows, int k) {
    const int reach = int(std::ceil(kernel.support() / dp)) + 1;
    double sum = 0;
    for (int j = 0; j < rows; ++j)
        for (int a = -reach; a <= reach; ++a)
            for (int b = (D == 3 ? -reach : 0); b <= (D == 3 ? reach : 0); ++b) {
                const double r = dp * std::sqrt(double((j - k) * (j - k) + a * a + b * b));
                sum += kernel.value(real(r));
            }
    return sum;
}

template <int D>
void equalise_wall_masses(ParticleGroup& walls, std::size_t begin, std::size_t end, double dp, double rho0,
                          const CubicSplineKernel<D>& kernel, int rows) {
    // The walls [begin, end) on their own, sorted into cells; `order` maps them back.
    ParticleGroup pts = positions_of<D>(walls, begin, end);
    CellGrid<D> grid;
    std::vector<std::uint32_t> order;
    grid.build(pts, kernel.support(), Domain<D>{}, nullptr, &order);
    const VectorRef<D> x = vector_field<D>(pts, "position");
    std::vector<double> ideal(rows);
    for (int k = 0; k < rows; ++k) ideal[k] = lattice_wall_kernel_sum(kernel, dp, rows, k);
    const double lattice_mass = rho0 * std::pow(dp, D);
    const float* depth = walls.scalar_data("wall_depth");
    const ScalarRef mass = walls.scalar("mass");
    for (std::size_t w = 0; w < pts.size(); ++w) {
        double sum = 0;
        grid.for_each_neighbour(x, x[w], [&](std::size_t, const Vec<D>&, real r2) { sum += kernel.value(std::sqrt(r2)); });
        const std::size_t i = begin + (order.empty() ? w : order[w]);
        const int layer = std::clamp(int(std::lround(depth[i] / dp - 0.5)), 0, rows - 1);
        mass[i] = real(lattice_mass * std::clamp(ideal[layer] / sum, 0.25, 2.0));
    }
}

template double lattice_wall_kernel_sum<2>(const CubicSplineKernel<2>&, double, int, int);
template double lattice_wall_kernel_sum<3>(const CubicSplineKernel<3>&, double, int, int);
template void equalise_wall_masses<2>(ParticleGroup&, std::size_t, std::size_t, double, double, const CubicSplineKernel<2>&, int);
template void equalise_wall_masses<3>(ParticleGroup&, std::size_t, std::size_t, double, double, const CubicSplineKernel<3>&, int);

}  // namespace sphcast
