// Cavity analysis on constructed particle sets (no solver): lattices of particles of volume
// dp^D fill known regions, so fill fractions, pocket sizes and fill times have known answers.
// VTI files are read back by VTK itself (tests/tools/read_vti.py under /usr/bin/python3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <omp.h>
#include <unistd.h>

#include "sphcast/analysis/occupancy.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/output/vti.hpp"
#include "sphcast/output/voids_csv.hpp"
#include "sphcast/physics/flow_fields.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "../support/vtk_reader.hpp"

namespace sphcast {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;
constexpr double h_over_dp = 1.3;  // the cases' smoothing ratio

template <int D>
using P = Vec<D, double>;

template <int D>
using Region = std::function<bool(const P<D>&)>;

// Particle positions and volumes, as the grid's basic sample() takes them.
template <int D>
struct Cloud {
    std::vector<Vec<D>> x;
    std::vector<real> volume;
};

// Particles at shift + (i + 1/2) dp on every axis of [0, n dp)^D, those where keep holds.
template <int D>
Cloud<D> lattice(double dp, int n, const Region<D>& keep, double shift = 0) {
    Cloud<D> p;
    std::array<int, D> i{};
    while (true) {
        P<D> x;
        for (int a = 0; a < D; ++a) x[a] = shift + (i[a] + 0.5) * dp;
        if (keep(x)) {
            Vec<D> xf;
            for (int a = 0; a < D; ++a) xf[a] = static_cast<real>(x[a]);
            p.x.push_back(xf);
            p.volume.push_back(static_cast<real>(std::pow(dp, D)));
        }
        int a = 0;
        while (a < D && ++i[a] >= n) i[a++] = 0;
        if (a == D) break;
    }
    return p;
}

template <int D>
P<D> filled(double v) {
    P<D> x;
    for (int a = 0; a < D; ++a) x[a] = v;
    return x;
}

template <int D>
bool everywhere(const P<D>&) { return true; }

template <int D>
double dist(const P<D>& x, const P<D>& c) { return std::sqrt(norm2(x - c)); }

// The unit box [0, 1]^D with cells of width dp and the given cavity.
template <int D>
OccupancyGrid<D> unit_box(double dp, const Region<D>& cavity = everywhere<D>) {
    return OccupancyGrid<D>(filled<D>(0), filled<D>(1), dp, cavity);
}

template <int D>
void sample(OccupancyGrid<D>& g, double time, const Cloud<D>& p, double dp) {
    g.sample(time, p.x, p.volume, h_over_dp * dp);
}

// ---- fill fraction ----------------------------------------------------------------------

TEST(Occupancy2D, SquareHalfFullGivesHalf) {
    const double dp = 0.02;
    auto g = unit_box<2>(dp);
    sample(g, 0.0, lattice<2>(dp, 50, [](const P<2>& x) { return x[1] < 0.5; }), dp);
    EXPECT_NEAR(g.fill_fraction(), 0.5, 0.01);
    EXPECT_EQ(g.cavity_cells(), 2500u);
    EXPECT_NEAR(g.cavity_measure(), 1.0, 1e-12);
}

// The metal's share of the volume follows the metal, where the cell count follows the cells:
// a lattice over the whole box with every fifth particle taken out (a fifth of it air, finer
// than a cell) leaves each cell about 0.8 full, so every cell counts as metal but the volume is
// 0.8; half the box full gives half both ways.
TEST(Occupancy2D, MetalVolumeFractionCountsAirFinerThanACell) {
    const double dp = 0.02;
    auto g = unit_box<2>(dp);
    sample(g, 0.0, lattice<2>(dp, 50, [](const P<2>& x) { return x[1] < 0.5; }), dp);
    EXPECT_NEAR(g.metal_volume_fraction(), 0.5, 0.01);
    Cloud<2> porous;
    const Cloud<2> full = lattice<2>(dp, 50, everywhere<2>);
    for (std::size_t k = 0; k < full.x.size(); ++k) {
        const int i = int(full.x[k][0] / dp), j = int(full.x[k][1] / dp);
        if ((i + 2 * j) % 5 == 0) continue;  // one in five, spread evenly
        porous.x.push_back(full.x[k]);
        porous.volume.push_back(full.volume[k]);
    }
    sample(g, 1.0, porous, dp);
    EXPECT_EQ(g.fill_fraction(), 1.0);
    EXPECT_NEAR(g.metal_volume_fraction(), 0.8, 0.02);
}

TEST(Occupancy2D, CircleHalfFullGivesHalfWithAnOffsetLattice) {
    // Particles a third of a spacing off the cell centres, so no cell centre sits on a particle.
    const double dp = 0.02;
    const P<2> c{{0.5, 0.5}};
    const auto disc = [c](const P<2>& x) { return dist<2>(x, c) < 0.5; };
    auto g = unit_box<2>(dp, disc);
    sample(g, 0.0, lattice<2>(dp, 50, [&](const P<2>& x) { return disc(x) && x[1] < 0.5; }, dp / 3), dp);
    EXPECT_NEAR(g.fill_fraction(), 0.5, 0.01);
    EXPECT_NEAR(g.cavity_measure(), pi * 0.25, 0.01);
}

TEST(Occupancy2D, FullSquareIsFullIntoItsCorners) {
    const double dp = 0.02;
    auto g = unit_box<2>(dp);
    sample(g, 0.0, lattice<2>(dp, 50, everywhere<2>), dp);
    EXPECT_EQ(g.metal_cells(), g.cavity_cells());
    EXPECT_TRUE(g.voids().empty());
}

TEST(Occupancy2D, EmptyCavityIsOneUnventedPocketWithoutMetal) {
    auto g = unit_box<2>(0.05);
    sample(g, 0.0, Cloud<2>{}, 0.05);
    EXPECT_EQ(g.fill_fraction(), 0.0);
    const auto v = g.voids();
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].cells, 400u);
    EXPECT_EQ(v[0].metal_fraction, 0.0);
    EXPECT_FALSE(v[0].trapped());
}

TEST(Occupancy3D, CubeHalfFullGivesHalf) {
    const double dp = 0.05;
    auto g = unit_box<3>(dp);
    sample(g, 0.0, lattice<3>(dp, 20, [](const P<3>& x) { return x[2] < 0.5; }), dp);
    EXPECT_NEAR(g.fill_fraction(), 0.5, 0.01);
    EXPECT_NEAR(g.cavity_measure(), 1.0, 1e-12);
}

TEST(Occupancy3D, FullCubeIsFullIntoItsCorners) {
    // Un-normalised, the kernel sum in a corner cell is only about 0.45 with h = 1.3 dp.
    const double dp = 0.05;
    auto g = unit_box<3>(dp);
    sample(g, 0.0, lattice<3>(dp, 20, everywhere<3>), dp);
    EXPECT_EQ(g.metal_cells(), g.cavity_cells());
    EXPECT_TRUE(g.voids().empty());
}

// ---- air pockets ------------------------------------------------------------------------

TEST(Occupancy2D, HoleInFilledSquareIsOneTrappedPocket) {
    const double dp = 0.02, r = 0.15;
    const P<2> c{{0.4, 0.6}};
    auto g = unit_box<2>(dp);
    sample(g, 0.0, lattice<2>(dp, 50, [&](const P<2>& x) { return dist<2>(x, c) >= r; }), dp);
    const auto v = g.voids();
    ASSERT_EQ(v.size(), 1u);
    EXPECT_NEAR(v[0].measure, pi * r * r, 2 * pi * r * dp);  // within one cell row of the rim
    EXPECT_NEAR(v[0].centroid[0], c[0], dp / 2);
    EXPECT_NEAR(v[0].centroid[1], c[1], dp / 2);
    EXPECT_NEAR(v[0].box_min[0], c[0] - r, dp);
    EXPECT_NEAR(v[0].box_max[1], c[1] + r, dp);
    EXPECT_EQ(v[0].metal_fraction, 1.0);
    EXPECT_FALSE(v[0].vented);
    EXPECT_TRUE(v[0].trapped());
    EXPECT_EQ(v[0].id, 0);
}

// Full square but for a pocket 0.3 wide and 0.2 deep under the top wall: of its boundary,
// 15 faces touch the wall and 10 + 10 + 15 touch metal.
Cloud<2> pocket_under_top_wall(double dp) {
    return lattice<2>(dp, 50, [](const P<2>& x) { return !(x[1] > 0.8 && x[0] > 0.3 && x[0] < 0.6); });
}

TEST(Occupancy2D, PocketAgainstWallHasWallFaces) {
    const double dp = 0.02;
    auto g = unit_box<2>(dp);
    sample(g, 0.0, pocket_under_top_wall(dp), dp);
    const auto v = g.voids();
    ASSERT_EQ(v.size(), 1u);
    EXPECT_NEAR(v[0].metal_fraction, 35.0 / 50.0, 0.05);
    EXPECT_NEAR(v[0].measure, 0.06, 0.7 * dp);  // 0.7 = length of its metal boundary
    EXPECT_NEAR(v[0].centroid[0], 0.45, dp / 2);
    EXPECT_NEAR(v[0].box_max[1], 1.0, 1e-12);
    EXPECT_TRUE(v[0].trapped());
}

TEST(Occupancy2D, VentInPocketMarksItVented) {
    const double dp = 0.02;
    auto g = unit_box<2>(dp);
    sample(g, 0.0, pocket_under_top_wall(dp), dp);
    const auto vented = g.voids({P<2>{{0.45, 0.99}}});
    ASSERT_EQ(vented.size(), 1u);
    EXPECT_TRUE(vented[0].vented);
    EXPECT_FALSE(vented[0].trapped());
    // A vent in the metal or outside the grid vents nothing.
    const auto elsewhere = g.voids({P<2>{{0.1, 0.1}}, P<2>{{5.0, 5.0}}});
    ASSERT_EQ(elsewhere.size(), 1u);
    EXPECT_FALSE(elsewhere[0].vented);
}

TEST(Occupancy2D, MinCellsDropsSmallPockets) {
    const double dp = 0.02;
    const P<2> big{{0.3, 0.3}}, small{{0.75, 0.75}};
    auto g = unit_box<2>(dp);
    sample(g, 0.0, lattice<2>(dp, 50, [&](const P<2>& x) {
               return dist<2>(x, big) >= 0.15 && dist<2>(x, small) >= 0.05;
           }), dp);
    const auto all = g.voids();
    ASSERT_EQ(all.size(), 2u);
    const std::size_t small_cells = std::min(all[0].cells, all[1].cells);
    const auto large = g.voids({}, small_cells + 1);
    ASSERT_EQ(large.size(), 1u);
    EXPECT_NEAR(large[0].centroid[0], big[0], dp / 2);
    EXPECT_EQ(large[0].id, 0);
}

TEST(Occupancy3D, SphericalBubbleInFilledCube) {
    const double dp = 0.04, r = 0.25;
    const P<3> c = filled<3>(0.5);
    auto g = unit_box<3>(dp);
    sample(g, 0.0, lattice<3>(dp, 25, [&](const P<3>& x) { return dist<3>(x, c) >= r; }), dp);
    const auto v = g.voids();
    ASSERT_EQ(v.size(), 1u);  // and none in the cube's corners
    EXPECT_NEAR(v[0].measure, 4.0 / 3.0 * pi * r * r * r, 0.1 * 4.0 / 3.0 * pi * r * r * r);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(v[0].centroid[a], c[a], dp / 2);
    EXPECT_EQ(v[0].metal_fraction, 1.0);
    EXPECT_TRUE(v[0].trapped());
}

// ---- fill times ------------------------------------------------------------------------

TEST(Occupancy2D, FillTimeIsTheFirstSampleWithMetal) {
    const double dp = 0.02;
    const auto lower = lattice<2>(dp, 50, [](const P<2>& x) { return x[1] < 0.5; });
    auto g = unit_box<2>(dp);
    sample(g, 0.1, lower, dp);
    sample(g, 0.2, lattice<2>(dp, 50, everywhere<2>), dp);
    sample(g, 0.3, lower, dp);  // metal leaving cells does not change when they filled
    EXPECT_NEAR(g.fill_fraction(), 0.5, 0.01);
    std::size_t first = 0, second = 0;
    for (std::size_t k = 0; k < g.cell_count(); ++k) {
        const double t = g.fill_time(k);
        EXPECT_TRUE(t == 0.1 || t == 0.2) << "cell " << k << " filled at " << t;
        EXPECT_EQ(t == 0.1, g.centre(k)[1] < 0.5) << "cell " << k << " filled at " << t;
        first += (t == 0.1);
        second += (t == 0.2);
    }
    EXPECT_EQ(first, 1250u);
    EXPECT_EQ(second, 1250u);
}

TEST(Occupancy2D, LastToFillIsTheLastAddedRegion) {
    const double dp = 0.02;
    const auto corner = [](const P<2>& x) { return x[0] > 0.8 && x[1] > 0.8; };
    auto g = unit_box<2>(dp);
    sample(g, 1.0, lattice<2>(dp, 50, [&](const P<2>& x) { return !corner(x); }), dp);

    const LastToFill<2> open = g.last_to_fill();
    EXPECT_NEAR(open.centroid[0], 0.9, dp);
    EXPECT_NEAR(open.centroid[1], 0.9, dp);
    EXPECT_EQ(open.never_filled_cells, open.cells);
    EXPECT_EQ(open.last_time, never_filled);

    sample(g, 2.0, lattice<2>(dp, 50, everywhere<2>), dp);
    const LastToFill<2> last = g.last_to_fill(0.02);
    EXPECT_NEAR(last.centroid[0], 0.9, dp);
    EXPECT_NEAR(last.centroid[1], 0.9, dp);
    EXPECT_NEAR(last.measure, 0.04, 0.4 * dp);  // 0.4 = length of the corner's metal boundary
    EXPECT_GE(last.cells, 50u);                 // at least 2 % of 2500 cells
    EXPECT_EQ(last.first_time, 2.0);
    EXPECT_EQ(last.last_time, 2.0);
    EXPECT_EQ(last.never_filled_cells, 0u);
}

TEST(Occupancy2D, LastToFillOfEverythingIsTheWholeCavity) {
    const double dp = 0.05;
    auto g = unit_box<2>(dp);
    sample(g, 1.0, lattice<2>(dp, 20, [](const P<2>& x) { return x[0] < 0.5; }), dp);
    sample(g, 3.0, lattice<2>(dp, 20, everywhere<2>), dp);
    const LastToFill<2> all = g.last_to_fill(1.0);
    EXPECT_EQ(all.cells, g.cavity_cells());
    EXPECT_NEAR(all.centroid[0], 0.5, 1e-12);
    EXPECT_EQ(all.first_time, 1.0);
    EXPECT_EQ(all.last_time, 3.0);
}

// ---- determinism and input checks ------------------------------------------------------

// A jittered lattice, so that the kernel sums are not symmetric and rounding would show.
Cloud<3> jittered_cube_with_bubble(double dp) {
    auto p = lattice<3>(dp, 25, [](const P<3>& x) { return dist<3>(x, filled<3>(0.5)) >= 0.25; });
    unsigned state = 12345;
    for (auto& x : p.x)
        for (int a = 0; a < 3; ++a) {
            state = state * 1664525u + 1013904223u;
            x[a] += static_cast<real>(0.3 * dp * ((state >> 8) / double(1u << 24) - 0.5));
        }
    return p;
}

OccupancyGrid<3> sampled_with_threads(int threads, const Cloud<3>& p, double dp) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    auto g = unit_box<3>(dp, [](const P<3>& x) { return x[0] + x[1] < 1.7; });
    sample(g, 0.5, p, dp);
    omp_set_num_threads(before);
    return g;
}

TEST(Occupancy3D, SameResultWithOneAndTwoThreads) {
    const double dp = 0.04;
    const auto p = jittered_cube_with_bubble(dp);
    const auto one = sampled_with_threads(1, p, dp);
    const auto two = sampled_with_threads(2, p, dp);
    EXPECT_EQ(one.metal_flags(), two.metal_flags());
    EXPECT_EQ(one.fill_times(), two.fill_times());
    EXPECT_EQ(one.fill_fraction(), two.fill_fraction());
    const auto v1 = one.voids(), v2 = two.voids();
    ASSERT_EQ(v1.size(), v2.size());
    ASSERT_GE(v1.size(), 1u);
    for (std::size_t k = 0; k < v1.size(); ++k) {
        EXPECT_EQ(v1[k].cells, v2[k].cells);
        EXPECT_EQ(v1[k].centroid, v2[k].centroid);
        EXPECT_EQ(v1[k].metal_fraction, v2[k].metal_fraction);
    }
}

// The run's particles: the melt and the inlet set carry metal, the walls do not. The lower
// half of the box is fluid below y = 0.25 and inlet particles above it, the upper half walls.
TEST(Occupancy2D, ParticlesSampleUsesFluidAndInletGroupsOnly) {
    const double dp = 0.05;
    const auto fluid = lattice<2>(dp, 20, [](const P<2>& x) { return x[1] < 0.25; });
    const auto inlet = lattice<2>(dp, 20, [](const P<2>& x) { return x[1] > 0.25 && x[1] < 0.5; });
    const auto walls = lattice<2>(dp, 20, [](const P<2>& x) { return x[1] > 0.5; });
    const real rho = 1000, m = static_cast<real>(rho * dp * dp);
    Particles<2> p;
    declare_flow_fields(p, FlowFieldOptions{});
    for (const auto& x : fluid.x) add_fluid_particle<2>(p, x, Vec<2>{}, m, rho);
    for (const auto& x : inlet.x) {
        const std::size_t k = p.inlet.append();
        vector_field<2>(p.inlet, "position").set(k, x);
        p.inlet.scalar("mass")[k] = m;
        p.inlet.scalar("density")[k] = rho;
        p.inlet.scalar("control_row")[k] = real(k % 2);  // control and virtual rows alike
    }
    for (const auto& x : walls.x) add_wall_particle<2>(p, x, m, rho, Vec<2>{{0, -1}}, 0);
    ASSERT_GT(p.inlet.size(), 0u);
    auto g = unit_box<2>(dp);
    g.sample(0.0, p, h_over_dp * dp);
    EXPECT_NEAR(g.fill_fraction(), 0.5, 0.01);
}

TEST(Occupancy2D, RejectsBadInput) {
    EXPECT_THROW(unit_box<2>(0.0), InputError);
    EXPECT_THROW(unit_box<2>(0.1, [](const P<2>&) { return false; }), InputError);
    EXPECT_THROW(OccupancyGrid<2>(filled<2>(1), filled<2>(0), 0.1, everywhere<2>), InputError);
    auto g = unit_box<2>(0.1);
    EXPECT_THROW(g.sample(0.0, std::vector<Vec<2>>(3), std::vector<real>(2), 0.1), InputError);
    EXPECT_THROW(g.sample(0.0, std::vector<Vec<2>>{}, std::vector<real>{}, 0.0), InputError);
    EXPECT_THROW(g.last_to_fill(0.0), InputError);
    EXPECT_THROW(g.last_to_fill(1.5), InputError);
}

// ---- output ------------------------------------------------------------------------------

fs::path temp_file(const std::string& name) {
    return fs::path(::testing::TempDir()) / ("sphcast-occupancy-" + std::to_string(::getpid()) + "-" + name);
}

TEST(OccupancyCsv, OneRowPerVoidPerTime) {
    const double dp = 0.02;
    auto g = unit_box<2>(dp);
    CsvTable table = voids_table<2>();
    sample(g, 0.5, pocket_under_top_wall(dp), dp);
    add_void_rows(table, 0.5, g.voids({P<2>{{0.45, 0.99}}}));
    sample(g, 0.75, lattice<2>(dp, 50, [](const P<2>& x) { return dist<2>(x, P<2>{{0.5, 0.5}}) > 0.1; }), dp);
    const auto bubble = g.voids();
    add_void_rows(table, 0.75, bubble);
    const fs::path path = temp_file("voids.csv");
    write_voids_csv(path, table);

    std::vector<std::string> header;
    const auto rows = read_csv_numbers(path, &header);
    fs::remove(path);
    EXPECT_EQ(header, (std::vector<std::string>{"time", "id", "measure", "x", "y", "cells", "metal_fraction",
                                                 "vented"}));
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0][0], 0.5);
    EXPECT_EQ(rows[0][7], 1.0);
    EXPECT_EQ(rows[1][0], 0.75);
    EXPECT_EQ(rows[1][1], 0.0);
    EXPECT_NEAR(rows[1][2], bubble[0].measure, 1e-9 * bubble[0].measure);
    EXPECT_NEAR(rows[1][3], 0.5, dp / 2);
    EXPECT_EQ(rows[1][5], double(bubble[0].cells));
    EXPECT_EQ(rows[1][6], 1.0);
    EXPECT_EQ(rows[1][7], 0.0);
}

TEST(OccupancyCsv, ThreeDimensionalTableHasZ) {
    const auto table = voids_table<3>();
    EXPECT_EQ(table.columns().size(), 9u);
    EXPECT_EQ(table.columns()[5], "z");
    CsvTable wrong = voids_table<2>();
    EXPECT_THROW(add_void_rows<3>(wrong, 0.0, std::vector<Void<3>>(1)), std::invalid_argument);
}

// What VTK read from a .vti file, as printed by read_vti.py.
struct VtiView {
    std::vector<double> dimensions, origin, spacing;
    long cells = -1;
    std::map<std::string, std::vector<double>> cell, field;
};

std::vector<double> rest_as_numbers(std::istringstream& in) {
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

using test::command_output;

VtiView read_with_vtk(const fs::path& file) {
    VtiView view;
    std::istringstream lines(
        command_output("/usr/bin/python3 " SPHCAST_SOURCE_DIR "/tests/tools/read_vti.py '" + file.string() + "'"));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string tag, name;
        int components = 0;
        in >> tag;
        if (tag == "dimensions") view.dimensions = rest_as_numbers(in);
        else if (tag == "origin") view.origin = rest_as_numbers(in);
        else if (tag == "spacing") view.spacing = rest_as_numbers(in);
        else if (tag == "cells") in >> view.cells;
        else if (tag == "cell" || tag == "field") {
            in >> name >> components;
            (tag == "cell" ? view.cell : view.field)[name] = rest_as_numbers(in);
        }
    }
    return view;
}

template <int D>
void expect_cell_data_matches(const VtiView& vtk, const OccupancyGrid<D>& g) {
    ASSERT_EQ(vtk.cells, static_cast<long>(g.cell_count()));
    ASSERT_EQ(vtk.cell.at("cavity").size(), g.cell_count());
    ASSERT_EQ(vtk.cell.at("metal").size(), g.cell_count());
    ASSERT_EQ(vtk.cell.at("fill_time").size(), g.cell_count());
    for (std::size_t k = 0; k < g.cell_count(); ++k) {
        EXPECT_EQ(vtk.cell.at("cavity")[k], g.cavity(k) ? 1 : 0) << k;
        EXPECT_EQ(vtk.cell.at("metal")[k], g.metal(k) ? 1 : 0) << k;
        const double t = g.cavity(k) && g.fill_time(k) != never_filled ? g.fill_time(k) : -1;
        EXPECT_EQ(vtk.cell.at("fill_time")[k], t) << k;
    }
}

TEST(Vti2D, VtkReadsTheFillTimeMap) {
    const double dp = 0.1;
    // 10 x 5 cells, the cavity those with centres left of x = 0.25; metal below y = 0.2, then 0.4.
    OccupancyGrid<2> g(P<2>{{-0.5, 0.0}}, P<2>{{0.5, 0.5}}, dp, [](const P<2>& x) { return x[0] < 0.25; });
    const auto below = [dp](double y) {
        auto p = lattice<2>(dp, 10, [y](const P<2>& x) { return x[1] < y; });
        for (auto& x : p.x) x[0] -= 0.5f;
        return p;
    };
    sample(g, 0.25, below(0.2), dp);
    sample(g, 0.5, below(0.4), dp);
    ASSERT_GT(g.metal_cells(), 0u);
    ASSERT_LT(g.metal_cells(), g.cavity_cells());

    const fs::path path = temp_file("grid2.vti");
    write_vti(path, g, 0.5);
    const VtiView vtk = read_with_vtk(path);
    fs::remove(path);
    EXPECT_EQ(vtk.dimensions, (std::vector<double>{11, 6, 2}));
    EXPECT_EQ(vtk.origin, (std::vector<double>{-0.5, 0.0, -0.05}));
    EXPECT_EQ(vtk.spacing, (std::vector<double>{0.1, 0.1, 0.1}));
    EXPECT_EQ(vtk.field.at("TimeValue"), std::vector<double>{0.5});
    expect_cell_data_matches(vtk, g);
    EXPECT_EQ(vtk.cell.at("fill_time")[0], 0.25);   // cell (0, 0): first sample
    EXPECT_EQ(vtk.cell.at("fill_time")[30], 0.5);   // cell (0, 3): second sample
    EXPECT_EQ(vtk.cell.at("fill_time")[40], -1.0);  // cell (0, 4): never
    EXPECT_EQ(vtk.cell.at("cavity")[9], 0.0);       // cell (9, 0): outside the cavity
}

TEST(Vti3D, VtkReadsTheFillTimeMap) {
    const double dp = 0.25;
    OccupancyGrid<3> g(filled<3>(0), P<3>{{1.0, 0.75, 0.5}}, dp, [](const P<3>& x) { return x[0] > 0.25; });
    const auto p = lattice<3>(dp, 4, [](const P<3>& x) { return x[2] < 0.25; });
    g.sample(2.0, p.x, p.volume, h_over_dp * dp);
    ASSERT_GT(g.metal_cells(), 0u);

    const fs::path path = temp_file("grid3.vti");
    write_vti(path, g, 2.0);
    const VtiView vtk = read_with_vtk(path);
    fs::remove(path);
    EXPECT_EQ(vtk.dimensions, (std::vector<double>{5, 4, 3}));
    EXPECT_EQ(vtk.origin, (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(vtk.spacing, (std::vector<double>{0.25, 0.25, 0.25}));
    expect_cell_data_matches(vtk, g);
    EXPECT_EQ(vtk.cell.at("fill_time")[1], 2.0);    // cell (1, 0, 0)
    EXPECT_EQ(vtk.cell.at("fill_time")[13], -1.0);  // cell (1, 0, 1)
}

}  // namespace
}  // namespace sphcast
