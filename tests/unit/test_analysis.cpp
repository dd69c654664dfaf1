#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sphcast/analysis/dam_break.hpp"
#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/analysis/neighbour_spacing.hpp"
#include "sphcast/analysis/poiseuille.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/physics/flow_fields.hpp"
#include "sphcast/run/validation_probe.hpp"
#include "sphcast/solver/add_particles.hpp"

namespace sphcast {
namespace {

std::vector<FrontSample> martin_moyce() {
    return read_front_csv(std::string(SPHCAST_SOURCE_DIR) + "/cases/data/martin_moyce_n2_front.csv");
}

// Z of the experimental table at T, linear between rows (T within the table).
double experiment_at(const std::vector<FrontSample>& e, double T) {
    for (std::size_t i = 1; i < e.size(); ++i)
        if (T <= e[i].T) return e[i - 1].Z + (T - e[i - 1].T) / (e[i].T - e[i - 1].T) * (e[i].Z - e[i - 1].Z);
    return e.back().Z;
}

// A densely sampled "simulation" Z(T) = scale * Z_exp(T + lead) on T in [0, t_end].
std::vector<FrontSample> synthetic_run(const std::vector<FrontSample>& e, double lead, double scale, double t_end) {
    std::vector<FrontSample> s;
    for (int k = 0; k * 0.01 <= t_end + 1e-9; ++k) {
        const double T = k * 0.01;
        s.push_back({T, scale * experiment_at(e, T + lead)});
    }
    return s;
}

std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(FrontData, ReadsTheMartinMoyceTable) {
    const auto e = martin_moyce();
    ASSERT_EQ(e.size(), 16u);
    EXPECT_DOUBLE_EQ(e.front().T, 0.0);
    EXPECT_DOUBLE_EQ(e.front().Z, 1.0);
    EXPECT_DOUBLE_EQ(e.back().T, 3.33);
    EXPECT_DOUBLE_EQ(e.back().Z, 4.11);
}

TEST(FrontData, BadLineNamesFileAndLine) {
    const std::string path = write_temp("bad_front.csv", "T,Z\n0.1,1.0\n0.2;1.1\n");
    try {
        read_front_csv(path);
        FAIL() << "no exception";
    } catch (const InputError& err) {
        EXPECT_NE(std::string(err.what()).find(path + ":3:"), std::string::npos) << err.what();
    }
    std::remove(path.c_str());
}

TEST(FrontData, RejectsMissingHeaderAndDecreasingTime) {
    const std::string no_header = write_temp("no_header.csv", "0.1,1.0\n");
    const std::string backwards = write_temp("backwards.csv", "T,Z\n0.2,1.0\n0.1,1.1\n");
    EXPECT_THROW(read_front_csv(no_header), InputError);
    EXPECT_THROW(read_front_csv(backwards), InputError);
    EXPECT_THROW(read_front_csv(::testing::TempDir() + "does_not_exist.csv"), InputError);
    std::remove(no_header.c_str());
    std::remove(backwards.c_str());
}

TEST(CompareFront, ExperimentalFrontSpeedIs1298) {
    const auto e = martin_moyce();
    const FrontMetrics m = compare_front(e, e);
    EXPECT_NEAR(m.speed_exp, 1.298, 0.002);
}

// A dam break that ends before the speed fit's window (T = 1.4 ... 3.0; a = 57.15 mm: t = 0.0756
// ... 0.162 s) is refused before it runs, naming the key and the time it needs.
TEST(CompareFront, RunEndingBeforeTheFitWindowIsRefusedUpFront) {
    const std::string file = std::string(SPHCAST_SOURCE_DIR) + "/cases/dam_break_2d.yaml";
    try {
        make_validation_probe<2>(read_case(file, {"time.end=0.05"}));
        ADD_FAILURE() << "a dam break ending at T = 0.93 was accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("time.end"), std::string::npos) << what;
        EXPECT_NE(what.find("at least 0.0756 s (the whole window: 0.162 s)"), std::string::npos) << what;
        EXPECT_NE(what.find("ends at T = 0.926"), std::string::npos) << what;
    }
    EXPECT_NE(make_validation_probe<2>(read_case(file, {"time.end=0.08"})), nullptr);
    EXPECT_EQ(make_validation_probe<2>(read_case(file, {"time.end=0.05", "validation.type=none"})), nullptr);
}

TEST(CompareFront, RecoversTheGateLag) {
    const auto e = martin_moyce();
    const FrontMetrics m = compare_front(synthetic_run(e, 0.2, 1.0, 3.1), e);
    EXPECT_NEAR(m.best_shift, 0.2, 0.002);
    EXPECT_LT(m.shifted_rms, 1e-3);
    EXPECT_GT(m.raw_rms, 0.05);  // a front that leads the experiment
}

TEST(CompareFront, ScaledFrontGivesTheScaleAsError) {
    const auto e = martin_moyce();
    const FrontMetrics m = compare_front(synthetic_run(e, 0.0, 1.1, 3.3), e);
    EXPECT_NEAR(m.raw_rms, 0.1, 1e-6);
    EXPECT_NEAR(m.raw_max, 0.1, 1e-6);
    EXPECT_NEAR(m.speed_error, 0.1, 0.01);
}

TEST(CompareFront, ShortRunComparesOnlyTheRowsItCovers) {
    const auto e = martin_moyce();
    const FrontMetrics m = compare_front(synthetic_run(e, 0.0, 1.0, 2.0), e, 1.4, 2.0);
    EXPECT_EQ(m.points, 7);  // 0.41 ... 1.98
    EXPECT_NEAR(m.raw_rms, 0, 1e-12);
    EXPECT_THROW(compare_front({{0, 1}, {0.2, 1.01}}, e), InputError);
}

TEST(CompareFront, RejectsUnorderedSimulation) {
    const auto e = martin_moyce();
    EXPECT_THROW(compare_front({{0, 1}, {2, 2}, {1, 3}, {3, 4}}, e), InputError);
}

constexpr double gap = 1e-3, nu = 1e-6, g = 2e-4;  // the shared README's check

TEST(Poiseuille, StartsFromRest) {
    const double u_max = poiseuille_peak(gap, nu, g);
    for (int i = 0; i <= 20; ++i)
        EXPECT_LT(std::abs(poiseuille_velocity(i * gap / 20, 0, gap, nu, g)), 1e-6 * u_max) << "i = " << i;
}

TEST(Poiseuille, AlmostSteadyAfterOneViscousTime) {
    const double u_max = poiseuille_peak(gap, nu, g);
    EXPECT_NEAR(poiseuille_velocity(gap / 2, gap * gap / nu, gap, nu, g) / u_max, 0.99995, 5e-6);
}

TEST(Poiseuille, SteadyProfileIsTheParabola) {
    EXPECT_DOUBLE_EQ(poiseuille_peak(gap, nu, g), g * gap * gap / (8 * nu));
    for (double y : {0.0, 0.1 * gap, 0.37 * gap, 0.5 * gap, gap}) {
        const double parabola = g / (2 * nu) * y * (gap - y);
        EXPECT_DOUBLE_EQ(poiseuille_velocity(y, INFINITY, gap, nu, g), parabola);
        EXPECT_DOUBLE_EQ(poiseuille_velocity(y, -1, gap, nu, g), parabola);
    }
}

TEST(Poiseuille, SolvesTheStartUpEquation) {
    // u_t = nu u_yy + g by central differences, at an early time when the series matters.
    const double t = 0.05 * gap * gap / nu, dt = 1e-4 * t, dy = 1e-3 * gap;
    for (double y : {0.2 * gap, 0.5 * gap, 0.8 * gap}) {
        const auto u = [&](double yy, double tt) { return poiseuille_velocity(yy, tt, gap, nu, g); };
        const double u_t = (u(y, t + dt) - u(y, t - dt)) / (2 * dt);
        const double u_yy = (u(y + dy, t) - 2 * u(y, t) + u(y - dy, t)) / (dy * dy);
        EXPECT_LT(std::abs(u_t - nu * u_yy - g), 1e-4 * g) << "y = " << y;
    }
}

TEST(Poiseuille, ProfileErrorIsNormalisedByThePeak) {
    const double t = 0.1 * gap * gap / nu, u_max = poiseuille_peak(gap, nu, g);
    std::vector<double> y, exact, off;
    for (int i = 0; i <= 10; ++i) {
        y.push_back(i * gap / 10);
        exact.push_back(poiseuille_velocity(y.back(), t, gap, nu, g));
        off.push_back(exact.back() + 0.02 * u_max);
    }
    EXPECT_NEAR(profile_l2_error(y, exact, t, gap, nu, g), 0, 1e-12);
    EXPECT_NEAR(profile_l2_error(y, off, t, gap, nu, g), 0.02, 1e-9);
    EXPECT_THROW(profile_l2_error(y, {1.0}, t, gap, nu, g), InputError);
}

TEST(FitLine, RecoversAnExactLineAndRejectsDegenerateInput) {
    const LineFit f = fit_line({1000, 1001, 1002, 1003}, {-2, -4.5, -7, -9.5});
    EXPECT_NEAR(f.slope, -2.5, 1e-9);
    EXPECT_NEAR(f.intercept, 2498, 1e-6);
    EXPECT_THROW(fit_line({1}, {2}), InputError);
    EXPECT_THROW(fit_line({1, 1, 1}, {2, 3, 4}), InputError);
    EXPECT_THROW(fit_line({1, 2}, {2}), InputError);
}

// Groups with the fields of the paper's scheme and no particles.
template <int D>
Particles<D> empty_particles() {
    Particles<D> p;
    declare_flow_fields(p, FlowFieldOptions{});
    return p;
}

// Fluid particles on a square lattice of the given spacing, the first row at spacing/2 above y = 0.
template <int D>
void add_block(Particles<D>& p, double spacing, const std::array<int, D>& n) {
    int total = 1;
    for (int a = 0; a < D; ++a) total *= n[a];
    for (int k = 0; k < total; ++k) {
        Vec<D> x;
        int r = k;
        for (int a = 0; a < D; ++a) {
            x[a] = real((r % n[a] + 0.5) * spacing);
            r /= n[a];
        }
        add_fluid_particle<D>(p, x, Vec<D>::zero(), 1, 1000);
    }
}

// A fluid particle at rest on the given position.
template <int D>
void add_drop(Particles<D>& p, const std::array<double, D>& x) {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = real(x[a]);
    add_fluid_particle<D>(p, v, Vec<D>::zero(), 1, 1000);
}

// The front reads the fluid group only: walls are another group and never count.
TEST(DamBreakFront, IgnoresSprayAheadOfTheBlock2D) {
    const double dx = 0.01;
    Particles<2> p = empty_particles<2>();
    add_block<2>(p, dx, {20, 40});
    add_drop<2>(p, {0.5, 0.005});                            // lone drop on the floor
    for (int i = 0; i < 3; ++i) add_drop<2>(p, {0.4 + 0.01 * i, 0.005});  // 2 neighbours each
    for (int i = 0; i < 4; ++i) add_drop<2>(p, {0.6 + 0.005 * i, 0.5});   // dense, but far above the floor
    EXPECT_NEAR(dam_break_front<2>(p.fluid, dx, 0.0), 0.195, 1e-6);
}

TEST(DamBreakFront, ClumpOfFourOnTheFloorCounts) {
    const double dx = 0.01;
    Particles<2> p = empty_particles<2>();
    add_block<2>(p, dx, {20, 40});
    for (int i = 0; i < 4; ++i) add_drop<2>(p, {0.4 + 0.01 * (i % 2), 0.005 + 0.01 * (i / 2)});
    EXPECT_NEAR(dam_break_front<2>(p.fluid, dx, 0.0), 0.41, 1e-6);
    EXPECT_NEAR(dam_break_front<2>(p.fluid, dx, 0.1), 0.195, 1e-6);  // below a raised floor: not in the layer
}

TEST(DamBreakFront, UsesTheGivenVerticalAxisIn3D) {
    const double dx = 0.02;
    Particles<3> p = empty_particles<3>();
    add_block<3>(p, dx, {15, 6, 12});
    add_drop<3>(p, {0.9, 0.05, 0.01});
    for (int i = 0; i < 8; ++i)  // a 2x2x2 clump low in y, high in z
        add_drop<3>(p, {0.6 + dx * (i % 2), 0.01 + dx * ((i / 2) % 2), 0.5 + dx * (i / 4)});
    EXPECT_NEAR(dam_break_front<3>(p.fluid, dx, 0.0), 0.29, 1e-6);
    EXPECT_NEAR(dam_break_front<3>(p.fluid, dx, 0.0, 1), 0.62, 1e-6);
}

TEST(DamBreakFront, NoFluidGivesNaNAndBadArgumentsThrow) {
    Particles<2> p = empty_particles<2>();
    add_wall_particle<2>(p, {{0, 0}}, 1, 1000, {{0, 1}}, 0);
    EXPECT_TRUE(std::isnan(dam_break_front<2>(p.fluid, 0.01, 0.0)));
    EXPECT_THROW(dam_break_front<2>(p.fluid, 0.0, 0.0), InputError);
    EXPECT_THROW(dam_break_front<2>(p.fluid, 0.01, 0.0, 0), InputError);
}

// A distributed run's front (DamBreakProbe): each part's own front, the largest of them as the
// bound, the parts' neighbourhoods of it concatenated: the whole set's front exactly, for parts
// cut across the front (where a part's own front is short of neighbours) and for parts
// scattered at random. The melt: a block, a jittered tongue along the floor thinning to spray.
TEST(DamBreakFront, PartsFindTheWholeSetsFront) {
    const double dx = 0.01;
    std::vector<std::array<double, 2>> melt;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 40; ++j) melt.push_back({(i + 0.5) * dx, (j + 0.5) * dx});
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx);
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < (i < 20 ? 3 : i < 26 ? 2 : 1); ++j)
            melt.push_back({0.2 + (i + 0.5) * dx + jitter(random), (j + 0.5) * dx + jitter(random)});
    auto of = [](const std::vector<std::array<double, 2>>& points) {
        Particles<2> p = empty_particles<2>();
        for (const auto& x : points) add_drop<2>(p, x);
        return p;
    };
    const double whole = dam_break_front<2>(of(melt).fluid, dx, 0.0);
    ASSERT_GT(whole, 0.4);  // on the tongue, past the block
    auto from_parts = [&](const std::vector<int>& part, int parts) {
        std::vector<Particles<2>> p;
        for (int q = 0; q < parts; ++q) {
            std::vector<std::array<double, 2>> mine;
            for (std::size_t i = 0; i < melt.size(); ++i)
                if (part[i] == q) mine.push_back(melt[i]);
            p.push_back(of(mine));
        }
        double bound = -std::numeric_limits<double>::infinity();
        for (const auto& q : p) {
            const double own = dam_break_front<2>(q.fluid, dx, 0.0);
            if (!std::isnan(own)) bound = std::max(bound, own);
        }
        std::vector<double> near;
        for (const auto& q : p)
            for (double v : dam_break_front_neighbourhood<2>(q.fluid, dx, 0.0, bound)) near.push_back(v);
        EXPECT_LT(near.size(), 2 * melt.size() / 4);  // the front's neighbourhood, not the melt
        return dam_break_front_of<2>(near, dx, 0.0);
    };
    int short_of_neighbours = 0;
    for (double cut = whole - 2 * dx; cut <= whole + 0.5 * dx; cut += 0.25 * dx) {
        std::vector<int> part;
        for (const auto& x : melt) part.push_back(x[0] < cut ? 0 : 1);
        Particles<2> behind = empty_particles<2>();
        for (std::size_t i = 0; i < melt.size(); ++i)
            if (part[i] == 0) add_drop<2>(behind, melt[i]);
        if (dam_break_front<2>(behind.fluid, dx, 0.0) < whole) ++short_of_neighbours;
        EXPECT_EQ(from_parts(part, 2), whole) << "cut at x = " << cut;
    }
    EXPECT_GT(short_of_neighbours, 0);  // some cuts leave the part behind with a shorter front
    for (int parts : {2, 3, 4}) {
        std::uniform_int_distribution<int> pick(0, parts - 1);
        std::vector<int> part;
        for (std::size_t i = 0; i < melt.size(); ++i) part.push_back(pick(random));
        EXPECT_EQ(from_parts(part, parts), whole) << parts << " scattered parts";
    }
}

// A 250 k-particle block (an O(N^2) search would not end): its front is its last column.
TEST(DamBreakFront, LargeBlockFrontIsItsLastColumn) {
    const double dx = 0.001;
    Particles<2> p = empty_particles<2>();
    add_block<2>(p, dx, {500, 500});
    EXPECT_NEAR(dam_break_front<2>(p.fluid, dx, 0.0), 0.4995, 1e-6);
}

// The residual height is the top of the first column of fluid from the back wall, the
// particles' tops half a spacing above their centres; the taller spray further on is ignored.
TEST(DamBreakHeight, TopOfTheColumnAtTheBackWall) {
    const double dx = 0.01;
    Particles<2> p = empty_particles<2>();
    add_block<2>(p, dx, {20, 40});
    add_drop<2>(p, {0.05, 0.8});
    EXPECT_NEAR(dam_break_height<2>(p.fluid, dx, 0.0, 0.0), 0.40, 1e-6);
    EXPECT_NEAR(dam_break_height<2>(p.fluid, dx, 0.0, 0.1), 0.30, 1e-6);
    EXPECT_TRUE(std::isnan(dam_break_height<2>(p.fluid, dx, 0.5, 0.0)));  // no fluid by that wall
}

// Against Martin & Moyce's height data: none for the data itself, 10 % for data 10 % higher,
// over the rows the run covers only.
TEST(CompareHeight, RelativeErrorOverTheCoveredRows) {
    const auto data = read_two_column_csv(std::string(SPHCAST_SOURCE_DIR) + "/cases/data/martin_moyce_n2_height.csv", "tau", "H");
    ASSERT_EQ(data.size(), 17u);
    EXPECT_DOUBLE_EQ(compare_height(data, data).rms, 0.0);
    std::vector<FrontSample> high;
    for (const FrontSample& r : data)
        if (r.T <= 2.6) high.push_back({r.T, 1.1 * r.Z});
    const HeightMetrics m = compare_height(high, data);
    EXPECT_NEAR(m.rms, 0.1, 1e-9);
    EXPECT_NEAR(m.max, 0.1, 1e-9);
    EXPECT_EQ(m.points, 11);
}

// The sums read the fluid group's predicted velocity and density at t, not the half-step ones
// (walls and the inlet set are other groups).
TEST(FieldStats, SumsEnergiesOverFluidOnly) {
    Particles<2> p = empty_particles<2>();
    const std::size_t a = add_fluid_particle<2>(p, {{1, 2}}, {{3, 4}}, 2, 1010);  // |v| = 5
    add_fluid_particle<2>(p, {{0, -1}}, {{0, 1}}, 0.5, 990);
    vector_field<2>(p.fluid, "velocity_half").set(a, {{30, 40}});
    p.fluid.scalar("density_half")[a] = 2000;
    const FieldStats<2> s = field_stats<2>(p.fluid, 1000, Vec<2, double>{{0, -9.81}});
    EXPECT_EQ(s.fluid_count, 2u);
    EXPECT_DOUBLE_EQ(s.total_mass, 2.5);
    EXPECT_DOUBLE_EQ(s.max_speed, 5);
    EXPECT_NEAR(s.max_density_deviation, 0.01, 1e-7);        // density is stored as float
    EXPECT_DOUBLE_EQ(s.kinetic_energy, 0.5 * 2 * 25 + 0.5 * 0.5 * 1);
    EXPECT_DOUBLE_EQ(s.potential_energy, 2 * 9.81 * 2 + 0.5 * 9.81 * -1);
}

TEST(FieldStats, ThreeDimensionsAndBadDensity) {
    Particles<3> p = empty_particles<3>();
    add_fluid_particle<3>(p, {{0, 0, 3}}, {{1, 2, 2}}, 4, 1000);  // |v| = 3
    const FieldStats<3> s = field_stats<3>(p.fluid, 1000, Vec<3, double>{{0, 0, -10}});
    EXPECT_DOUBLE_EQ(s.kinetic_energy, 18);
    EXPECT_DOUBLE_EQ(s.potential_energy, 120);
    EXPECT_DOUBLE_EQ(s.max_density_deviation, 0);
    EXPECT_THROW(field_stats<3>(p.fluid, 0, Vec<3, double>{}), InputError);
}

// A distributed run's series row: the sums of the pieces, added as integers, are those of the
// whole set bit for bit, whichever way it is split and ordered; a piece's ghost copies of other
// processes' particles (field "halo" = 1) count nowhere.
TEST(FieldStats, PiecesAddUpToTheWholeBitForBit) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-5, 5), m(0.1f, 3.0f);
    Particles<3> whole = empty_particles<3>();
    std::vector<std::pair<Vec<3>, Vec<3>>> states;
    for (int i = 0; i < 3000; ++i) {
        const Vec<3> x{{u(rng), u(rng), u(rng)}}, v{{10 * u(rng), u(rng), 0.01f * u(rng)}};
        add_fluid_particle<3>(whole, x, v, m(rng), 1000 + 10 * u(rng));
        states.push_back({x, v});
    }
    const Vec<3, double> g{{0, 0, -9.81}};
    const FieldStats<3> one = field_stats<3>(whole.fluid, 1000, g);

    std::vector<Particles<3>> pieces(3);
    for (Particles<3>& piece : pieces) {
        piece = empty_particles<3>();
        piece.fluid.declare({"halo", FieldType::u8, 1, FieldRole::marker, false, ""});
    }
    const float* mass = whole.fluid.scalar_data("mass");
    const float* density = whole.fluid.scalar_data("density");
    for (std::size_t i = whole.fluid.size(); i-- > 0;) {  // backwards: another order
        Particles<3>& piece = pieces[rng() % 3];
        add_fluid_particle<3>(piece, states[i].first, states[i].second, mass[i], density[i]);
        if (rng() % 4 == 0) {  // and a ghost copy of it on another process
            Particles<3>& other = pieces[rng() % 3];
            const std::size_t k = add_fluid_particle<3>(other, states[i].first, states[i].second, mass[i], density[i]);
            integer_field<std::uint8_t>(other.fluid, "halo")[k] = 1;
        }
    }
    std::vector<std::int64_t> sums(FieldSums::integers, 0);
    std::array<double, 2> most{0, 0};
    for (const Particles<3>& piece : pieces) {
        const FieldSums s = field_sums<3>(piece.fluid, 1000, g);
        const std::vector<std::int64_t> part = s.sums();
        for (std::size_t k = 0; k < sums.size(); ++k) sums[k] += part[k];
        for (int k = 0; k < 2; ++k) most[k] = std::max(most[k], s.maxima()[k]);
    }
    const FieldStats<3> added = FieldSums::from(sums, most).stats<3>();
    EXPECT_EQ(added.fluid_count, 3000u);
    EXPECT_EQ(added.kinetic_energy, one.kinetic_energy);
    EXPECT_EQ(added.potential_energy, one.potential_energy);
    EXPECT_EQ(added.total_mass, one.total_mass);
    EXPECT_EQ(added.max_speed, one.max_speed);
    EXPECT_EQ(added.max_density_deviation, one.max_density_deviation);
    // And they are the exact sums: the masses are floats, whose sum a long double holds exactly here.
    long double exact_mass = 0;
    for (std::size_t i = 0; i < whole.fluid.size(); ++i) exact_mass += mass[i];
    EXPECT_EQ(one.total_mass, double(exact_mass));
}

// A 10 x 10 lattice at dp = 0.01 m: every particle's nearest neighbour one dp away. Shift every
// other column by 0.6 dp towards its left neighbour (columns paired 0.4 dp apart, 1.6 dp to the
// next pair): all nearest distances 0.4 dp, all paired. One lone particle 5 dp from the rest is
// left out; a set without neighbours has none counted.
TEST(NeighbourSpacing, LatticeOneSpacingPairedColumnsLessThanHalf) {
    const double dp = 0.01;
    Particles<2> lattice = empty_particles<2>(), paired = empty_particles<2>();
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
            add_fluid_particle<2>(lattice, {{real(i * dp), real(j * dp)}}, {}, 1, 1000);
            add_fluid_particle<2>(paired, {{real((i - 0.6 * (i % 2)) * dp), real(j * dp)}}, {}, 1, 1000);
        }
    add_fluid_particle<2>(lattice, {{real(0.14), real(0.05)}}, {}, 1, 1000);
    const NeighbourSpacing l = neighbour_spacing<2>(lattice.fluid, dp);
    EXPECT_EQ(l.counted, 100u);
    EXPECT_NEAR(l.mean, 1.0, 1e-5);
    EXPECT_NEAR(l.min, 1.0, 1e-5);
    EXPECT_EQ(l.paired_share, 0.0);
    const NeighbourSpacing p = neighbour_spacing<2>(paired.fluid, dp);
    EXPECT_EQ(p.counted, 100u);
    EXPECT_NEAR(p.mean, 0.4, 1e-5);
    EXPECT_EQ(p.paired_share, 1.0);

    Particles<3> apart = empty_particles<3>();
    add_fluid_particle<3>(apart, {{0, 0, 0}}, {}, 1, 1000);
    add_fluid_particle<3>(apart, {{0, 0, real(3 * dp)}}, {}, 1, 1000);
    EXPECT_EQ(neighbour_spacing<3>(apart.fluid, dp).counted, 0u);
    add_fluid_particle<3>(apart, {{real(0.3 * dp), real(0.3 * dp), real(3 * dp)}}, {}, 1, 1000);
    const NeighbourSpacing a = neighbour_spacing<3>(apart.fluid, dp);
    EXPECT_EQ(a.counted, 2u);
    EXPECT_NEAR(a.min, std::sqrt(0.18), 1e-5);
    EXPECT_EQ(a.paired_share, 1.0);
    EXPECT_THROW(neighbour_spacing<3>(apart.fluid, 0), InputError);
}

// A jittered 12^3 lattice (jitter up to 0.3 dp, so some particles stand closer than dp / 2) cut
// at x = 6 dp into two parts, each with ghost copies of the other's particles within 2 dp of
// the cut, in another order: the parts' sums add up to the whole set's figures bit for bit, and
// the mean is the brute-force mean of the nearest distances. Without the ghosts the parts'
// particles by the cut lose their nearest neighbours and the mean reads otherwise.
TEST(NeighbourSpacing, PartsWithGhostCopiesAddUpToTheWholeBitForBit) {
    const double dp = 0.01;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    std::vector<Vec<3>> x;
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j)
            for (int k = 0; k < 12; ++k)
                x.push_back({{real((i + jitter(rng)) * dp), real((j + jitter(rng)) * dp), real((k + jitter(rng)) * dp)}});
    Particles<3> whole = empty_particles<3>();
    for (const Vec<3>& p : x) add_fluid_particle<3>(whole, p, {}, 1, 1000);
    const NeighbourSpacing one = neighbour_spacing<3>(whole.fluid, dp);

    // Brute force: every particle's nearest distance within 2 dp, summed in long double.
    long double sum = 0;
    std::size_t counted = 0, paired = 0;
    for (std::size_t a = 0; a < x.size(); ++a) {
        double best2 = 4 * dp * dp;
        for (std::size_t b = 0; b < x.size(); ++b) {
            if (b == a) continue;
            double r2 = 0;
            for (int d = 0; d < 3; ++d) r2 = std::fma(double(x[a][d] - x[b][d]), double(x[a][d] - x[b][d]), r2);
            best2 = std::min(best2, r2);
        }
        if (!(best2 < 4 * dp * dp)) continue;
        sum += std::sqrt(best2) / dp;
        ++counted;
        paired += std::sqrt(best2) < 0.5 * dp;
    }
    EXPECT_EQ(one.counted, counted);
    EXPECT_NEAR(one.mean, double(sum / counted), 1e-6);  // the grid's distances are float
    EXPECT_EQ(one.paired_share, double(paired) / double(counted));
    EXPECT_GT(one.paired_share, 0.0);

    auto added = [&](bool with_ghosts) {
        std::vector<std::int64_t> nearest(ExactSum::integers, 0);
        NeighbourSpacingSums all;
        for (int part = 0; part < 2; ++part) {
            Particles<3> piece = empty_particles<3>();
            piece.fluid.declare({"halo", FieldType::u8, 1, FieldRole::marker, false, ""});
            for (std::size_t a = x.size(); a-- > 0;) {  // backwards: another order
                const bool mine = (x[a][0] < real(6 * dp)) == (part == 0);
                const bool near_cut = std::abs(double(x[a][0]) - 6 * dp) < 2.5 * dp;
                if (!mine && !(with_ghosts && near_cut)) continue;
                const std::size_t k = add_fluid_particle<3>(piece, x[a], {}, 1, 1000);
                integer_field<std::uint8_t>(piece.fluid, "halo")[k] = mine ? 0 : 1;
            }
            const NeighbourSpacingSums s = neighbour_spacing_sums<3>(piece.fluid, dp);
            std::vector<std::int64_t> v(ExactSum::integers);
            s.nearest.write(v);
            for (std::size_t k = 0; k < v.size(); ++k) nearest[k] += v[k];
            all.min = std::min(all.min, s.min);
            all.counted += s.counted;
            all.paired += s.paired;
        }
        all.nearest = ExactSum::read(nearest);
        return all.figures();
    };
    const NeighbourSpacing parts = added(true);
    EXPECT_EQ(parts.counted, one.counted);
    EXPECT_EQ(parts.mean, one.mean);
    EXPECT_EQ(parts.min, one.min);
    EXPECT_EQ(parts.paired_share, one.paired_share);
    EXPECT_GT(std::abs(added(false).mean - one.mean), 1e-3);
}

}  // namespace
}  // namespace sphcast
