// Wall particles on real dies: the two shipped paper dies and the boss die of the 3D fill
// test, placed as the case setup places them, the first layer dp/2 behind the drawn surface.
// Each layer holds about one particle per dp^2 of its surface, and no point of the die surface
// is far from a first-layer particle, where melt could slip between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/surface_features.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/surface_walls.hpp"
#include "../support/boss_die.hpp"

namespace sphcast {
namespace {

namespace fs = std::filesystem;
constexpr double mm = 1e-3;

fs::path source(const std::string& relative) { return fs::path(SPHCAST_SOURCE_DIR) / relative; }

// A die's surface as the case setup meshes it: the mesh size is the spacing.
SurfaceMesh die_mesh(const fs::path& file, double dp) { return read_cad(file, CadOptions{0.001, dp, 0}); }

// The depth of layer k behind the drawn surface in the case setup.
double layer_depth(int k, double dp) { return (k + 0.5) * dp; }

// The first layer's particles binned in cells of 1.5 dp, for distances to the nearest of them.
class SurfaceParticles {
public:
    SurfaceParticles(const WallPoints& w, double dp) : cell_(1.5 * dp) {
        for (std::size_t i = 0; i < w.size(); ++i)
            if (w.layer[i] == 0) cells_[key(cell(w.position[i]))].push_back(w.position[i]);
    }

    // To the nearest particle, or 1.5 dp where none is nearer.
    double distance(const Vec3d& x) const {
        double best2 = cell_ * cell_;
        const std::array<std::int64_t, 3> c = cell(x);
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j)
                for (int k = -1; k <= 1; ++k) {
                    const auto it = cells_.find(key({c[0] + i, c[1] + j, c[2] + k}));
                    if (it == cells_.end()) continue;
                    for (const Vec3d& p : it->second) best2 = std::min(best2, norm2(p - x));
                }
        return std::sqrt(best2);
    }

private:
    std::array<std::int64_t, 3> cell(const Vec3d& x) const {
        return {std::int64_t(std::floor(x[0] / cell_)), std::int64_t(std::floor(x[1] / cell_)), std::int64_t(std::floor(x[2] / cell_))};
    }
    static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
        return std::uint64_t(c[0] & 0x1FFFFF) << 42 | std::uint64_t(c[1] & 0x1FFFFF) << 21 | std::uint64_t(c[2] & 0x1FFFFF);
    }

    double cell_;
    std::unordered_map<std::uint64_t, std::vector<Vec3d>> cells_;
};

// The largest distance along the first layer from a point of the surface (a grid dp/8 fine on
// every triangle) to the nearest of its particles: the distance to it less, in quadrature, the
// layer's depth behind the surface.
double largest_surface_gap(const SurfaceMesh& m, const WallPoints& w, double dp) {
    const SurfaceParticles near(w, dp);
    const double depth = layer_depth(0, dp);
    double worst = 0;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        const Vec3d a = m.corner(t, 0), ab = m.corner(t, 1) - a, ac = m.corner(t, 2) - a;
        const int n = int(std::ceil(std::max({norm(ab), norm(ac), norm(ac - ab)}) / (dp / 8)));
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) worst = std::max(worst, near.distance(a + ab * (double(i) / n) + ac * (double(j) / n)));
    }
    return std::sqrt(std::max(0.0, worst * worst - depth * depth));
}

struct DieAtSpacing {
    std::string name;
    fs::path file;
    double dp;
};

// Without an inlet: its opening is a hole in the walls on purpose.
TEST(SurfaceWalls, EveryPointOfTheDieSurfacesHasAFirstLayerParticleWithinThreeQuartersOfASpacing) {
    const fs::path boss = test::boss_die_step();
    for (const DieAtSpacing& d : {DieAtSpacing{"die_model1", source("cases/geometry/die_model1.stl"), 1.5 * mm},
                                  DieAtSpacing{"die_model1", source("cases/geometry/die_model1.stl"), 3 * mm},
                                  DieAtSpacing{"die_model2", source("cases/geometry/die_model2.stl"), 1.5 * mm},
                                  DieAtSpacing{"die_model2", source("cases/geometry/die_model2.stl"), 3 * mm},
                                  DieAtSpacing{"boss_die", boss, 2 * mm}}) {
        const SurfaceMesh m = die_mesh(d.file, d.dp);
        const WallPoints w = surface_wall_points(m, {d.dp, 3, std::nullopt, 0, layer_depth(0, d.dp)});
        const double gap = largest_surface_gap(m, w, d.dp);
        std::printf("[ walls    ] %s at %.1f mm: %zu wall particles, %.0f per layer at one per dp^2, surface gap %.3f dp\n",
                    d.name.c_str(), d.dp / mm, w.size(), m.area() / (d.dp * d.dp), gap / d.dp);
        EXPECT_LE(gap, 0.75 * d.dp) << d.name << " at " << d.dp / mm << " mm";
    }
}

// The area of the surface d outside the die by Steiner's formula for a polyhedron: the faces
// moved out, a sector of a cylinder round each convex edge, less the faces' overlap at each
// concave one, and spherical patches at the corners whose total is the angle defect times d^2.
// Within 2 % of a Monte Carlo measure (the volume of a band round it, over its width) on both
// dies at 1.5 and 3 mm.
double offset_area(const SurfaceMesh& m, double d) {
    double edges = 0;
    for (const MeshEdge& e : surface_features(m).edges) {
        const double angle = std::acos(std::clamp(dot(m.face_normal(e.t0), m.face_normal(e.t1)), -1.0, 1.0));
        edges += norm(m.vertices[e.a] - m.vertices[e.b]) * (e.convex ? angle : -2 * std::tan(angle / 2));
    }
    double defect = 2 * std::numbers::pi * double(m.vertices.size());
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec3d a = unit_or_zero(m.corner(t, (k + 1) % 3) - m.corner(t, k)), b = unit_or_zero(m.corner(t, (k + 2) % 3) - m.corner(t, k));
            defect -= std::acos(std::clamp(dot(a, b), -1.0, 1.0));
        }
    return m.area() + edges * d + defect * d * d;
}

// The walls the case setup places, the feeding duct's included, against one particle per dp^2
// of each layer's own surface, dp/2, 3 dp/2 and 5 dp/2 behind the drawn one. The layers round
// a die's convex edges are larger than the die surface: die_model1's add up to 1.20 times its
// area times the layers at 1.5 mm, 1.40 times at 3 mm, where its 4 mm plate is 1.3 spacings
// thick (die_model2's: 1.12 and 1.24 times). The other measure is printed beside.
TEST(SurfaceWalls, ShippedDiesGetWallsAtLatticeDensity) {
    for (const char* name : {"die_model1", "die_model2"})
        for (double dp : {1.5 * mm, 3 * mm}) {
            const Case c = read_case(source(std::string("cases/") + name + "_3d.yaml").string(),
                                     {"particles.spacing=" + std::to_string(dp)});
            const SurfaceMesh m = die_mesh(source(std::string("cases/geometry/") + name + ".stl"), dp);
            const int rows = wall_layer_count(c);
            const double surface = m.area() / (dp * dp) * rows;
            double layers = 0;
            for (int k = 0; k < rows; ++k) layers += offset_area(m, layer_depth(k, dp)) / (dp * dp);
            const std::size_t walls = build_case_setup<3>(c).particles.wall.size();
            std::printf("[ walls    ] %s at %.1f mm: %zu wall particles; one per dp^2 gives %.0f on the die surface times %d "
                        "(%.2fx), %.0f on the layers' surfaces (%.2fx)\n",
                        name, dp / mm, walls, surface, rows, walls / surface, layers, walls / layers);
            EXPECT_LE(double(walls), 1.3 * layers) << name << " at " << dp / mm << " mm";
        }
}

}  // namespace
}  // namespace sphcast
