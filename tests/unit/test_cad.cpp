// CAD import, surface-mesh queries, inlet patches and surface wall particles. Shapes are
// built here with gmsh's OpenCASCADE API and written as STEP and STL, so every reader sees
// files made by a real CAD kernel; the two dies in cases/geometry are meshed coarsely.
#include <gtest/gtest.h>
#include <gmsh.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/gmsh_session.hpp"
#include "sphcast/geometry/inlet_patch.hpp"
#include "sphcast/geometry/mesh_repair.hpp"
#include "sphcast/geometry/surface_mesh.hpp"
#include "sphcast/geometry/triangle.hpp"
#include "sphcast/setup/surface_walls.hpp"

namespace sphcast {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;
constexpr double mm = 1e-3;

fs::path temp_dir() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("sphcast_cad_" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

fs::path die(const std::string& name) { return fs::path(SPHCAST_SOURCE_DIR) / "cases" / "geometry" / name; }

// OpenCASCADE's STEP writer reports to stdout whatever gmsh's options say; keep the test log readable.
class QuietStdout {
public:
    QuietStdout() : saved_(::dup(1)) {
        std::fflush(stdout);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::close(null);
    }
    ~QuietStdout() {
        std::fflush(stdout);
        ::dup2(saved_, 1);
        ::close(saved_);
    }

private:
    int saved_;
};

// Builds a solid (in mm) with gmsh, writes it as STEP and, meshed at `size` mm, as STL.
void write_solid(const std::function<void()>& build, const std::string& stem, double size, bool binary_stl = true) {
    GmshSession session;
    gmsh::model::add(stem);
    build();
    gmsh::model::occ::synchronize();
    {
        QuietStdout quiet;
        gmsh::write((temp_dir() / (stem + ".step")).string());
    }
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::model::mesh::generate(2);
    gmsh::option::setNumber("Mesh.Binary", binary_stl ? 1 : 0);
    gmsh::write((temp_dir() / (stem + ".stl")).string());
}

// 20 mm cube at the origin, cylinder r 10 mm, h 30 mm along z, sphere r 10 mm.
void cube() { gmsh::model::occ::addBox(0, 0, 0, 20, 20, 20); }
void cylinder() { gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, 30, 10); }
void sphere() { gmsh::model::occ::addSphere(0, 0, 0, 10); }

// The 12-triangle cube [0, 20 mm]^3 as ASCII STL, leaving out facet `skip` (-1: none).
fs::path coarse_cube_stl(const std::string& name, int skip = -1) {
    const double v[8][3] = {{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}, {0, 0, 20}, {20, 0, 20}, {20, 20, 20}, {0, 20, 20}};
    const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    const fs::path p = temp_dir() / name;
    std::ofstream out(p);
    out << "solid cube\n";
    for (int t = 0; t < 12; ++t) {
        if (t == skip) continue;
        out << " facet normal 0 0 0\n  outer loop\n";
        for (int k = 0; k < 3; ++k) out << "   vertex " << v[f[t][k]][0] << " " << v[f[t][k]][1] << " " << v[f[t][k]][2] << "\n";
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid cube\n";
    return p;
}

template <typename F>
std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

class CadFiles : public ::testing::Environment {
public:
    void SetUp() override {
        write_solid(cube, "cube", 2.5);
        write_solid(cube, "cube_ascii", 2.5, false);
        write_solid(cylinder, "cylinder", 1.0);
        write_solid(sphere, "sphere", 1.0);
    }
    void TearDown() override { fs::remove_all(temp_dir()); }
};
const auto* const cad_files = ::testing::AddGlobalTestEnvironment(new CadFiles);

CadOptions at(double mesh_size_mm) { return CadOptions{0.001, mesh_size_mm * mm, 0}; }

TEST(CadRead, CubeStepHasExactVolumeAndArea) {
    const SurfaceMesh m = read_cad(temp_dir() / "cube.step", at(2.5));
    EXPECT_TRUE(m.closed());
    EXPECT_NEAR(m.volume(), 8e-6, 8e-12);
    EXPECT_NEAR(m.area(), 2.4e-3, 2.4e-9);
    EXPECT_NEAR(m.bounds().min[0], 0, 1e-12);
    EXPECT_NEAR(m.bounds().max[2], 0.02, 1e-12);
    EXPECT_LE(m.longest_edge(), 2.5 * mm * 1.5);  // gmsh sizes are targets, not hard bounds
}

// gmsh sets the process-wide OpenMP thread count; reading a die must leave the caller's.
TEST(CadRead, ReadingKeepsTheCallersThreadCount) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(3);
    read_cad(temp_dir() / "cube.step", at(2.5));
    EXPECT_EQ(omp_get_max_threads(), 3);
    read_cad(temp_dir() / "cube.stl", at(2.5));
    EXPECT_EQ(omp_get_max_threads(), 3);
    omp_set_num_threads(before);
}

TEST(CadRead, CubeStlBinaryAndAsciiAgreeWithStep) {
    for (const char* f : {"cube.stl", "cube_ascii.stl"}) {
        const SurfaceMesh m = read_cad(temp_dir() / f, at(0));
        EXPECT_NEAR(m.volume(), 8e-6, 8e-12) << f;  // float32 STL coordinates of 0 and 20 are exact
        EXPECT_NEAR(m.area(), 2.4e-3, 2.4e-9) << f;
    }
}

TEST(CadRead, CylinderVolumeAndAreaWithinOnePercent) {
    const double r = 10 * mm, h = 30 * mm;
    for (const char* f : {"cylinder.step", "cylinder.stl"}) {
        const SurfaceMesh m = read_cad(temp_dir() / f, at(1.0));
        EXPECT_TRUE(m.closed()) << f;
        EXPECT_NEAR(m.volume(), pi * r * r * h, 0.01 * pi * r * r * h) << f;
        EXPECT_NEAR(m.area(), 2 * pi * r * h + 2 * pi * r * r, 0.01 * (2 * pi * r * h + 2 * pi * r * r)) << f;
    }
}

TEST(CadRead, LargeStlTrianglesAreRefinedToTheMeshSize) {
    const SurfaceMesh m = read_cad(coarse_cube_stl("coarse.stl"), at(3.0));
    EXPECT_LE(m.longest_edge(), 3.0 * mm + 1e-12);
    EXPECT_GT(m.triangles.size(), 12u * 16);
    EXPECT_TRUE(m.closed());
    EXPECT_NEAR(m.volume(), 8e-6, 1e-15);
}

TEST(CadRead, DieStepAndStlGiveTheSameVolume) {
    for (const char* name : {"die_model1", "die_model2"}) {
        const SurfaceMesh step = read_cad(die(std::string(name) + ".step"), at(4.0));
        const SurfaceMesh stl = read_cad(die(std::string(name) + ".stl"), at(0));
        EXPECT_TRUE(step.closed() && stl.closed()) << name;
        EXPECT_GT(step.volume(), 0) << name;
        EXPECT_NEAR(stl.volume(), step.volume(), 0.01 * step.volume()) << name;
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(stl.bounds().min[a], step.bounds().min[a], 0.5 * mm) << name;
            EXPECT_NEAR(stl.bounds().max[a], step.bounds().max[a], 0.5 * mm) << name;
        }
    }
    // OpenCASCADE's own volumes of the two solids: 32199.4 and 42499.1 mm^3.
    EXPECT_NEAR(read_cad(die("die_model1.step"), at(4.0)).volume(), 32199.4e-9, 0.01 * 32199.4e-9);
    EXPECT_NEAR(read_cad(die("die_model2.step"), at(4.0)).volume(), 42499.1e-9, 0.01 * 42499.1e-9);
}

TEST(CadRead, BadInputsNameTheFileAndTheProblem) {
    const std::string missing = input_error_of([] { read_cad(temp_dir() / "nope.step", {}); });
    EXPECT_NE(missing.find("nope.step"), std::string::npos) << missing;
    EXPECT_NE(missing.find("not found"), std::string::npos) << missing;

    std::ofstream(temp_dir() / "die.xyz") << "1 2 3\n";
    const std::string ext = input_error_of([] { read_cad(temp_dir() / "die.xyz", {}); });
    EXPECT_NE(ext.find("unsupported"), std::string::npos) << ext;
    EXPECT_NE(ext.find(".step, .stp"), std::string::npos) << ext;
    EXPECT_NE(ext.find(".stl"), std::string::npos) << ext;

    std::ofstream(temp_dir() / "garbage.step") << "this is not ISO-10303-21\n";
    const std::string garbage = input_error_of([] { read_cad(temp_dir() / "garbage.step", {}); });
    EXPECT_NE(garbage.find("garbage.step"), std::string::npos) << garbage;
    EXPECT_NE(garbage.find("could not read"), std::string::npos) << garbage;

    const std::string open = input_error_of([] { read_cad(coarse_cube_stl("holed.stl", 3), {}); });
    EXPECT_NE(open.find("holed.stl"), std::string::npos) << open;
    EXPECT_NE(open.find("not closed: 3 edges"), std::string::npos) << open;
    EXPECT_NE(open.find("open edge at (10.000, 20.000, 20.000) mm"), std::string::npos) << open;  // the diagonal

    std::ofstream(temp_dir() / "flat.stl") << "solid f\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                              "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid f\n";
    const std::string flat = input_error_of([] { read_cad(temp_dir() / "flat.stl", {}); });
    EXPECT_NE(flat.find("encloses no volume"), std::string::npos) << flat;
}

TEST(CadRead, WeldingClosesCracksWithinTheTolerance) {
    const fs::path p = temp_dir() / "cracked.stl";
    {
        std::ifstream in(coarse_cube_stl("crack_src.stl"));
        std::string s((std::istreambuf_iterator<char>(in)), {});
        s.replace(s.find("vertex 20 20 20"), 15, "vertex 20.0004 20 20");  // one corner copy 0.4 um off
        std::ofstream(p) << s;
    }
    EXPECT_NE(input_error_of([&] { read_cad(p, {}); }).find("not closed"), std::string::npos);
    const SurfaceMesh m = read_cad(p, CadOptions{0.001, 0, 1e-6});
    EXPECT_TRUE(m.closed());
    EXPECT_NEAR(m.volume(), 8e-6, 1e-10);
}

// Largest distance between the curved analytic surface and the mesh: the innermost point
// of any triangle on it (its vertices lie on the analytic surface); flat caps are exact.
double sagitta(const SurfaceMesh& m, const std::function<double(const Vec3d&)>& radial, double r) {
    double s = 0;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        if (std::fabs(m.face_normal(t)[2]) > 0.999) continue;
        const Vec3d c = (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) * (1.0 / 3);
        s = std::max(s, r - radial(c));
    }
    return 2 * s;  // the centroid is not the innermost point; twice its depth bounds it
}

void expect_inside_matches(const SurfaceMesh& m, const std::function<bool(const Vec3d&)>& analytic,
                           const std::function<double(const Vec3d&)>& band, double sag, const Box3& box) {
    std::mt19937 rng(7);
    int compared = 0, mismatches = 0, winding_mismatches = 0;
    for (int n = 0; n < 5000; ++n) {
        Vec3d x;
        for (int a = 0; a < 3; ++a) x[a] = std::uniform_real_distribution<double>(box.min[a], box.max[a])(rng);
        const bool in = m.inside(x);
        if (m.nearest(x).distance > 1e-6) winding_mismatches += in != (m.winding_number(x) > 0.5);
        if (band(x) <= sag + 1e-6) continue;
        ++compared;
        mismatches += in != analytic(x);
    }
    EXPECT_GT(compared, 4000);
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(winding_mismatches, 0);
}

TEST(SurfaceMesh, InsideAgreesWithAnalyticSphere) {
    const SurfaceMesh m = read_cad(temp_dir() / "sphere.stl", at(0));
    const double r = 10 * mm;
    auto radial = [](const Vec3d& x) { return norm(x); };
    const double sag = sagitta(m, radial, r);
    EXPECT_LT(sag, 0.05 * mm);
    expect_inside_matches(m, [&](const Vec3d& x) { return norm(x) < r; },
                          [&](const Vec3d& x) { return std::fabs(norm(x) - r); }, sag,
                          {{{-12 * mm, -12 * mm, -12 * mm}}, {{12 * mm, 12 * mm, 12 * mm}}});
}

TEST(SurfaceMesh, InsideAgreesWithAnalyticCylinder) {
    const SurfaceMesh m = read_cad(temp_dir() / "cylinder.stl", at(0));
    const double r = 10 * mm, h = 30 * mm;
    auto radial = [](const Vec3d& x) { return std::hypot(x[0], x[1]); };
    const double sag = sagitta(m, radial, r);
    expect_inside_matches(m, [&](const Vec3d& x) { return radial(x) < r && x[2] > 0 && x[2] < h; },
                          [&](const Vec3d& x) {
                              const double side = std::fabs(radial(x) - r), cap = std::min(std::fabs(x[2]), std::fabs(x[2] - h));
                              return std::min(side, cap);
                          },
                          sag, {{{-12 * mm, -12 * mm, -3 * mm}}, {{12 * mm, 12 * mm, 33 * mm}}});
}

TEST(SurfaceMesh, NearestOnCubeIsTheDistanceToTheBox) {
    const SurfaceMesh m = read_cad(coarse_cube_stl("near.stl"), at(0));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10 * mm, 30 * mm);
    for (int n = 0; n < 2000; ++n) {
        const Vec3d x{{u(rng), u(rng), u(rng)}};
        double out2 = 0, in = 1e9;
        for (int a = 0; a < 3; ++a) {
            const double below = -x[a], above = x[a] - 0.02;
            out2 += std::pow(std::max({below, above, 0.0}), 2);
            in = std::min({in, x[a], 0.02 - x[a]});
        }
        const bool inside = out2 == 0;
        const NearestPoint q = m.nearest(x);
        ASSERT_NEAR(q.distance, inside ? in : std::sqrt(out2), 1e-12);
        ASSERT_EQ(m.inside(x), inside);
        // The pseudo-normal tells the side: (x - q) . normal > 0 outside.
        if (q.distance > 1e-9) {
            ASSERT_EQ(dot(x - q.point, q.normal) > 0, !inside);
        }
    }
}

TEST(SurfaceMesh, OrientationMakesShellsOutwardAndVoidsInward) {
    SurfaceMesh m = read_cad(coarse_cube_stl("outer.stl"), at(0));
    SurfaceMesh inner = read_cad(coarse_cube_stl("inner.stl"), CadOptions{0.00025, 0, 0});  // [0, 5 mm]^3
    const auto base = std::uint32_t(m.vertices.size());
    for (Vec3d v : inner.vertices) m.vertices.push_back(v + Vec3d{{5 * mm, 5 * mm, 5 * mm}});
    for (std::size_t t = 0; t < inner.triangles.size(); ++t) {
        const Triangle& tr = inner.triangles[t];
        // Scramble: flip every other triangle so orientation has to be repaired.
        if (t % 2) m.triangles.push_back({base + tr[0], base + tr[2], base + tr[1]});
        else m.triangles.push_back({base + tr[0], base + tr[1], base + tr[2]});
    }
    std::swap(m.triangles[0][1], m.triangles[0][2]);
    m.orient_outward();
    EXPECT_NEAR(m.volume(), 8e-6 - 125e-9, 1e-15);
    EXPECT_FALSE(m.inside({{7.5 * mm, 7.5 * mm, 7.5 * mm}}));
    EXPECT_TRUE(m.inside({{2 * mm, 7.5 * mm, 7.5 * mm}}));
}

// The indexed queries on a real die (its speed is in `make bench`) against brute force over
// all 4 494 triangles: the same nearest distance, and inside wherever the winding number
// says so away from the surface.
TEST(SurfaceMesh, IndexedQueriesMatchBruteForceOnTheDie) {
    const SurfaceMesh m = read_cad(die("die_model2.stl"), at(0));
    const Box3 b = m.bounds();
    std::mt19937 rng(5);
    int inside = 0;
    for (int n = 0; n < 1500; ++n) {
        Vec3d x;
        for (int a = 0; a < 3; ++a) x[a] = std::uniform_real_distribution<double>(b.min[a], b.max[a])(rng);
        double nearest = 1e300;
        for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
            nearest = std::min(nearest, norm(x - closest_on_triangle(x, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)).point));
        ASSERT_NEAR(m.nearest(x).distance, nearest, 1e-12) << "query " << n;
        if (nearest < 1e-6) continue;
        const bool in = m.inside(x);
        ASSERT_EQ(in, m.winding_number(x) > 0.5) << "query " << n;
        inside += in;
    }
    EXPECT_GT(inside, 20);  // the die fills a fraction of its box: both answers are exercised
    EXPECT_LT(inside, 1480);
}

// Nearest other point of the same layer, brute force.
std::vector<double> layer_spacing(const WallPoints& w, int layer) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < w.size(); ++i) if (w.layer[i] == layer) idx.push_back(i);
    std::vector<double> out;
    for (std::size_t i : idx) {
        double best = 1e9;
        for (std::size_t j : idx) if (j != i) best = std::min(best, norm(w.position[i] - w.position[j]));
        out.push_back(best);
    }
    return out;
}

void expect_good_cube_walls(const SurfaceMesh& m, double dp, int rows) {
    const WallPoints w = surface_wall_points(m, {dp, rows, std::nullopt, 0});
    ASSERT_GT(w.size(), 0u);
    const auto sp = layer_spacing(w, 0);
    const double lo = *std::min_element(sp.begin(), sp.end()), hi = *std::max_element(sp.begin(), sp.end());
    EXPECT_GE(lo, 0.5 * dp - 1e-12);
    EXPECT_LE(hi, dp + 1e-12);
    for (std::size_t i = 0; i < w.size(); ++i) {
        const NearestPoint q = m.nearest(w.position[i]);
        ASSERT_TRUE(!m.inside(w.position[i]) || q.distance < 1e-9) << i;
        ASSERT_NEAR(q.distance, w.depth[i], 1e-6 * dp) << "layer " << w.layer[i];
        if (w.layer[i] > 0) ASSERT_NEAR(dot(w.normal[i], q.point - w.position[i]) / q.distance, 1.0, 1e-6);
        else ASSERT_NEAR(norm(w.normal[i]), 1.0, 1e-9);
    }
    // Leak check: every point of a fine lattice 0.1 dp inside any face has a layer-0 particle within 0.8 dp.
    std::vector<Vec3d> surface0;
    for (std::size_t i = 0; i < w.size(); ++i) if (w.layer[i] == 0) surface0.push_back(w.position[i]);
    const double L = 0.02, step = dp / 4;
    double worst = 0;
    const int n = int(L / step);
    for (int face = 0; face < 6; ++face)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                Vec3d x;
                const int a = face / 2;
                x[a] = face % 2 ? L - 0.1 * dp : 0.1 * dp;
                x[(a + 1) % 3] = std::clamp(i * step, 0.1 * dp, L - 0.1 * dp);
                x[(a + 2) % 3] = std::clamp(j * step, 0.1 * dp, L - 0.1 * dp);
                double best = 1e9;
                for (const Vec3d& p : surface0) best = std::min(best, norm2(p - x));
                worst = std::max(worst, std::sqrt(best));
            }
    EXPECT_LE(worst, 0.8 * dp);
    // The outer layers have no holes either, round the edges and corners included: any
    // point of the wall band has a particle within 0.8 dp.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-(rows - 1) * dp, L + (rows - 1) * dp);
    double band_worst = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vec3d x{{u(rng), u(rng), u(rng)}};
        const double d = m.nearest(x).distance;
        if (m.inside(x) || d > (rows - 1) * dp) continue;
        double best = 1e9;
        for (std::size_t i = 0; i < w.size(); ++i) best = std::min(best, norm2(w.position[i] - x));
        band_worst = std::max(band_worst, std::sqrt(best));
    }
    EXPECT_LE(band_worst, 0.8 * dp);
    std::printf("[ walls    ] %zu particles, layer-0 spacing %.3f..%.3f dp, surface gap %.3f dp, band gap %.3f dp\n",
                w.size(), lo / dp, hi / dp, worst / dp, band_worst / dp);
}

TEST(SurfaceWalls, CubeFromStepMesh) {
    expect_good_cube_walls(read_cad(temp_dir() / "cube.step", at(1.0)), 1.0 * mm, 3);
}

TEST(SurfaceWalls, CubeFromTwelveLargeTriangles) {
    expect_good_cube_walls(read_cad(coarse_cube_stl("walls.stl"), at(0)), 1.0 * mm, 3);
}

TEST(SurfaceWalls, InletOpeningWithFeedingDuct) {
    const SurfaceMesh m = read_cad(temp_dir() / "cube.step", at(2.0));
    const double dp = 1 * mm;
    InletPatch3D inlet;
    inlet.centre = {{0, 10 * mm, 10 * mm}};
    inlet.normal = {{1, 0, 0}};
    inlet.width = inlet.height = 8 * mm;
    check_inlet_patch(m, inlet, dp, "cube.step");
    const WallPoints w = surface_wall_points(m, {dp, 3, inlet, 6 * mm});
    // Inlet particles on the patch and up to the end of the duct keep 0.4 dp from every wall
    // (the die face's rim points sit on the rim, 0.5 dp from the lattice).
    double closest = 1e9;
    for (const Vec3d& x0 : inlet_lattice(inlet, dp))
        for (int j = 0; j <= 6; ++j) {
            const Vec3d x = x0 - Vec3d{{j * dp, 0, 0}};
            for (const Vec3d& p : w.position) closest = std::min(closest, norm(p - x));
        }
    EXPECT_GE(closest, 0.4 * dp - 1e-9);
    EXPECT_LE(closest, 0.75 * dp);  // and the duct wall is right there (rim points sit between lattice rows)
    int duct = 0;
    for (std::size_t i = 0; i < w.size(); ++i)
        if (w.position[i][0] < -3 * dp) {
            ++duct;
            const double s = std::fabs(w.position[i][1] - 10 * mm), t = std::fabs(w.position[i][2] - 10 * mm);
            ASSERT_GE(std::max(s, t), 4 * mm - 1e-9);                    // outside the rim
            ASSERT_GT(w.normal[i][1] * (10 * mm - w.position[i][1]) + w.normal[i][2] * (10 * mm - w.position[i][2]), 0);
        }
    EXPECT_GT(duct, 3 * 4 * 32);  // three rings of at least 32 points, four or more steps back
}

TEST(InletPatch, LatticeAndArea) {
    InletPatch3D r;
    r.centre = {{0, 0, 0}};
    r.normal = {{0, 0, 1}};
    r.width = 10 * mm; r.height = 6 * mm;
    EXPECT_EQ(inlet_lattice(r, 1 * mm).size(), 60u);
    EXPECT_NEAR(inlet_area(r), 60e-6, 1e-18);
    InletPatch3D c = r;
    c.shape = InletPatch3D::Shape::circle;
    c.radius = 6 * mm;
    int expected = 0;
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) expected += std::hypot(i - 5.5, j - 5.5) <= 5.5 + 1e-9;
    EXPECT_EQ(int(inlet_lattice(c, 1 * mm).size()), expected);
    EXPECT_NEAR(inlet_area(c), pi * 36e-6, 1e-15);
    for (const Vec3d& x : inlet_lattice(c, 1 * mm)) EXPECT_NEAR(x[2], 0, 1e-15);
}

TEST(InletPatch, KnownDieInletsPass) {
    const SurfaceMesh m1 = read_cad(die("die_model1.stl"), at(0));
    InletPatch3D a;
    a.centre = {{-70 * mm, 30 * mm, 2 * mm}};
    a.normal = {{1, 0, 0}};
    a.width = a.height = 10 * mm;
    EXPECT_NO_THROW(check_inlet_patch(m1, a, 1 * mm, "die_model1.stl"));
    const SurfaceMesh m2 = read_cad(die("die_model2.stl"), at(0));
    InletPatch3D b;
    b.centre = {{40 * mm, 25 * mm, -60 * mm}};
    b.normal = {{0, 0, 1}};
    b.shape = InletPatch3D::Shape::circle;
    b.radius = 6 * mm;
    EXPECT_NO_THROW(check_inlet_patch(m2, b, 1 * mm, "die_model2.stl"));
}

TEST(InletPatch, BadPatchesAreExplained) {
    const SurfaceMesh m = read_cad(coarse_cube_stl("inlet.stl"), at(0));
    InletPatch3D p;
    p.centre = {{0, 10 * mm, 10 * mm}};
    p.normal = {{1, 0, 0}};
    p.width = p.height = 8 * mm;
    const double dp = 1 * mm;
    EXPECT_NO_THROW(check_inlet_patch(m, p, dp, "inlet.stl"));

    InletPatch3D off = p;
    off.centre = {{-3 * mm, 10 * mm, 10 * mm}};
    const std::string e1 = input_error_of([&] { check_inlet_patch(m, off, dp, "inlet.stl"); });
    EXPECT_NE(e1.find("inlet.stl"), std::string::npos) << e1;
    EXPECT_NE(e1.find("(-3.00, 10.00, 10.00) mm is 3.00 mm from the cavity surface"), std::string::npos) << e1;
    EXPECT_NE(e1.find("(0.00, 10.00, 10.00) mm"), std::string::npos) << e1;

    InletPatch3D out = p;
    out.normal = {{-1, 0, 0}};
    const std::string e2 = input_error_of([&] { check_inlet_patch(m, out, dp, "inlet.stl"); });
    EXPECT_NE(e2.find("points out of the cavity"), std::string::npos) << e2;
    EXPECT_NE(e2.find("(1.000, 0.000, 0.000)"), std::string::npos) << e2;

    InletPatch3D narrow = p;
    narrow.height = 2.5 * mm;
    const std::string e3 = input_error_of([&] { check_inlet_patch(m, narrow, dp, "inlet.stl"); });
    EXPECT_NE(e3.find("narrower than 3 particle spacings"), std::string::npos) << e3;

    InletPatch3D overhang = p;
    overhang.centre = {{0, 18 * mm, 10 * mm}};
    const std::string e4 = input_error_of([&] { check_inlet_patch(m, overhang, dp, "inlet.stl"); });
    EXPECT_NE(e4.find("reaches off the cavity surface"), std::string::npos) << e4;
}

}  // namespace
}  // namespace sphcast
