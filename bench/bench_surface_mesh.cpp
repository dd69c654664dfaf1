// Cavity queries on the paper's second die (4 494 triangles): inside/outside tests and
// nearest-point queries per second through the mesh's index, as the wall set-up and the
// occupancy grid use them.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/surface_mesh.hpp"

#ifndef SPHCAST_SOURCE_DIR
#define SPHCAST_SOURCE_DIR "."
#endif

namespace {

using namespace sphcast;

const SurfaceMesh& die_model2() {
    static const SurfaceMesh m = read_cad(std::string(SPHCAST_SOURCE_DIR) + "/cases/geometry/die_model2.stl", CadOptions{0.001, 0, 0});
    return m;
}

std::vector<Vec3d> random_points(const SurfaceMesh& m, int n) {
    const Box3 b = m.bounds();
    std::mt19937 rng(5);
    std::vector<Vec3d> out(std::size_t(n), Vec3d{});
    for (Vec3d& x : out)
        for (int a = 0; a < 3; ++a) x[a] = std::uniform_real_distribution<double>(b.min[a], b.max[a])(rng);
    return out;
}

template <typename Query>
void surface_queries(benchmark::State& state, Query&& query) {
    const SurfaceMesh& m = die_model2();
    const std::vector<Vec3d> points = random_points(m, 10000);
    query(m, points[0]);  // builds the index
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(query(m, points[k]));
        k = (k + 1) % points.size();
    }
    state.counters["queries_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["triangles"] = double(m.triangles.size());
}

void surface_inside(benchmark::State& state) {
    surface_queries(state, [](const SurfaceMesh& m, const Vec3d& x) { return m.inside(x); });
}
void surface_nearest(benchmark::State& state) {
    surface_queries(state, [](const SurfaceMesh& m, const Vec3d& x) { return m.nearest(x).distance; });
}

BENCHMARK(surface_inside)->Name("surface_mesh/die_model2/inside")->Unit(benchmark::kMicrosecond);
BENCHMARK(surface_nearest)->Name("surface_mesh/die_model2/nearest")->Unit(benchmark::kMicrosecond);

}  // namespace
