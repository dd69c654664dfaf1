// Cell-grid neighbour search against brute force: the same neighbour set and pair vectors
// (minimum image on periodic axes), each pair once; the cell flags that let the wall passes
// skip particles far from the fluid; and a sort that moves every kept field of a particle
// group with its particle and leaves the rebuilt ones alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/core/particle_group.hpp"
#include "sphcast/neighbours/cell_grid.hpp"

namespace sphcast {
namespace {

// (neighbour id, x_ij) for one particle, sorted by id.
template <int D>
using NeighbourList = std::vector<std::pair<std::uint32_t, Vec<D>>>;

// A group with only what the grid reads (position) and an id to follow each particle by.
ParticleGroup positions_and_ids(const char* name, int dims) {
    ParticleGroup g(name);
    g.declare({"position", FieldType::f32, dims, FieldRole::state, true, ""});
    g.declare({"id", FieldType::u32, 1, FieldRole::property, true, ""});
    return g;
}

// N random particles in [0, 1)^D, ids first_id, first_id + 1, ...; on periodic axes up to 5%
// of the domain outside it, so that build() has to wrap them.
template <int D>
ParticleGroup random_particles(std::size_t n, const Domain<D>& domain, unsigned seed, const char* name = "fluid",
                               std::uint32_t first_id = 0) {
    std::mt19937 rng(seed);
    ParticleGroup g = positions_and_ids(name, D);
    g.append(n);
    const VectorRef<D> x = vector_field<D>(g, "position");
    std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> xi;
        for (int a = 0; a < D; ++a) {
            const double lo = domain.periodic[a] ? domain.min[a] - 0.05 * domain.length(a) : 0.0;
            const double hi = domain.periodic[a] ? domain.max[a] + 0.05 * domain.length(a) : 1.0;
            xi[a] = real(std::uniform_real_distribution<double>(lo, hi)(rng));
        }
        x.set(i, xi);
        id[i] = first_id + std::uint32_t(i);
    }
    return g;
}

template <int D>
void add_particle(ParticleGroup& g, const Vec<D>& x) {
    const std::size_t k = g.append();
    vector_field<D>(g, "position").set(k, x);
    integer_field<std::uint32_t>(g, "id")[k] = std::uint32_t(k);
}

// x_i - x_j with the same float operations as the grid: x_i shifted by plus or minus the
// domain length on a periodic axis where that gives the nearer image of x_j, then minus x_j.
template <int D>
Vec<D> pair_vector(const Vec<D>& xi, const Vec<D>& xj, const Domain<D>& domain) {
    Vec<D> shifted = xi;
    for (int a = 0; a < D; ++a) {
        if (!domain.periodic[a]) continue;
        const real len = real(domain.length(a));
        const real d = xi[a] - xj[a];
        if (d > len / 2) shifted[a] -= len;
        else if (d < -len / 2) shifted[a] += len;
    }
    return shifted - xj;
}

// Brute force over all pairs of targets (group t) and sources (group s): for each target id,
// the source ids within the support.
template <int D>
std::vector<NeighbourList<D>> brute_force(const ParticleGroup& t, const ParticleGroup& s, real support,
                                          const Domain<D>& domain) {
    const VectorRef<D> xt = vector_field<D>(t, "position"), xs = vector_field<D>(s, "position");
    const std::uint32_t *id_t = integer_field<std::uint32_t>(t, "id"), *id_s = integer_field<std::uint32_t>(s, "id");
    std::vector<NeighbourList<D>> out(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
        for (std::size_t j = 0; j < s.size(); ++j) {
            const Vec<D> x_ij = pair_vector(xt[i], xs[j], domain);
            if (norm2(x_ij) < support * support) out[id_t[i]].emplace_back(id_s[j], x_ij);
        }
    for (auto& list : out) std::sort(list.begin(), list.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return out;
}

template <int D>
std::vector<NeighbourList<D>> from_grid(const ParticleGroup& g, const CellGrid<D>& grid) {
    const VectorRef<D> x = vector_field<D>(g, "position");
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    std::vector<NeighbourList<D>> out(g.size());
    for (std::size_t i = 0; i < g.size(); ++i)
        grid.for_each_neighbour(x, x[i], [&](std::size_t j, const Vec<D>& x_ij, real) { out[id[i]].emplace_back(id[j], x_ij); });
    for (auto& list : out) std::sort(list.begin(), list.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return out;
}

// Builds the grid on random particles and checks every particle's neighbour list.
template <int D>
void expect_same_as_brute_force(std::size_t n, real support, const Domain<D>& domain, unsigned seed,
                                const std::vector<Vec<D>>& extra = {}) {
    ParticleGroup g = random_particles<D>(n, domain, seed);
    for (const Vec<D>& x : extra) add_particle<D>(g, x);
    std::vector<Vec<D>> before(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) before[k] = vector_field<D>(g, "position")[k];
    CellGrid<D> grid;
    grid.build(g, support, domain);
    const VectorRef<D> x = vector_field<D>(g, "position");
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");

    // Wrapped into [min, max) on periodic axes, moved by a whole domain length at most.
    for (std::size_t k = 0; k < g.size(); ++k)
        for (int a = 0; a < D; ++a) {
            const double moved = double(x[k][a]) - before[id[k]][a];
            if (!domain.periodic[a]) { EXPECT_EQ(moved, 0.0); continue; }
            EXPECT_GE(x[k][a], domain.min[a]);
            EXPECT_LT(x[k][a], domain.max[a]);
            EXPECT_NEAR(std::abs(moved), moved == 0 ? 0 : domain.length(a), 1e-6);
        }

    const auto expected = brute_force(g, g, support, domain), found = from_grid(g, grid);
    std::size_t pairs = 0;
    for (std::uint32_t i = 0; i < g.size(); ++i) {
        const auto& e = expected[i];
        const auto& f = found[i];
        pairs += e.size();
        ASSERT_EQ(f.size(), e.size()) << "particle id " << i;  // also catches a pair reported twice
        for (std::size_t k = 0; k < e.size(); ++k) {
            ASSERT_EQ(f[k].first, e[k].first) << "particle id " << i;
            for (int a = 0; a < D; ++a) EXPECT_EQ(f[k].second[a], e[k].second[a]) << "pair " << i << "-" << f[k].first;
        }
        ASSERT_TRUE(std::adjacent_find(f.begin(), f.end(), [](auto& a, auto& b) { return a.first == b.first; }) == f.end());
    }
    EXPECT_GT(pairs, 5 * g.size());  // the test is not vacuous: several neighbours per particle
}

template <int D>
Domain<D> unit_domain(std::array<bool, D> periodic) {
    Domain<D> d;
    d.periodic = periodic;
    for (int a = 0; a < D; ++a) { d.min[a] = 0; d.max[a] = 1; }
    return d;
}

TEST(NeighbourGrid, MatchesBruteForce2D) { expect_same_as_brute_force<2>(700, 0.08f, unit_domain<2>({false, false}), 1); }

TEST(NeighbourGrid, MatchesBruteForce3D) { expect_same_as_brute_force<3>(900, 0.15f, unit_domain<3>({false, false, false}), 2); }

TEST(NeighbourGrid, MatchesBruteForcePeriodic2D) {
    expect_same_as_brute_force<2>(700, 0.08f, unit_domain<2>({true, false}), 3);
    expect_same_as_brute_force<2>(700, 0.08f, unit_domain<2>({true, true}), 4);
}

TEST(NeighbourGrid, MatchesBruteForcePeriodic3D) {
    expect_same_as_brute_force<3>(900, 0.15f, unit_domain<3>({true, false, true}), 5);
    expect_same_as_brute_force<3>(900, 0.15f, unit_domain<3>({true, true, true}), 6);
}

// The smallest periodic axis allowed: 3 cells, so cells -1 and +1 are distinct but both wrap.
TEST(NeighbourGrid, MatchesBruteForceOnThreeCellPeriodicAxis) {
    Domain<2> d = unit_domain<2>({true, false});
    d.max[0] = 0.32;  // 3.2 supports -> 3 cells
    expect_same_as_brute_force<2>(300, 0.1f, d, 7);
}

TEST(NeighbourGrid, RejectsPeriodicAxisShorterThanThreeSupports) {
    Domain<2> d = unit_domain<2>({false, true});
    d.max[1] = 0.29;
    ParticleGroup g = random_particles<2>(50, d, 8);
    CellGrid<2> grid;
    EXPECT_THROW(grid.build(g, 0.1f, d), InputError);
}

// One particle far away must not blow up the cell count, and must not hide neighbours.
TEST(NeighbourGrid, FarOutlierKeepsCellCountBoundedAndResultsExact) {
    const std::vector<Vec<3>> outliers{Vec<3>{{1e4f, -3e3f, 0.5f}}, Vec<3>{{1e4f + 0.05f, -3e3f, 0.5f}}};
    expect_same_as_brute_force<3>(600, 0.15f, unit_domain<3>({false, false, false}), 9, outliers);
    ParticleGroup g = random_particles<3>(600, unit_domain<3>({false, false, false}), 9);
    for (const auto& x : outliers) add_particle<3>(g, x);
    CellGrid<3> grid;
    grid.build(g, 0.15f, Domain<3>{});
    EXPECT_LE(grid.cell_count(), 8 * g.size() + 1024);
}

// The cells CellGrid::layout lays over a group, recomputed: one support wide on open axes from
// the group's lowest position, len / floor(len / support) on periodic axes. (Valid while the
// cell count stays below its cap, which the caller checks against cell_count().)
struct Layout {
    std::array<double, 3> origin{}, size{}, top{};
    std::size_t cells = 1;
};

Layout layout_of(const ParticleGroup& g, real support, const Domain<3>& domain) {
    const VectorRef<3> x = vector_field<3>(g, "position");
    Layout l;
    for (int a = 0; a < 3; ++a) {
        real lo = x[0][a], hi = x[0][a];
        for (std::size_t i = 1; i < g.size(); ++i) { lo = std::min(lo, x[i][a]); hi = std::max(hi, x[i][a]); }
        const int n = domain.periodic[a] ? int(std::floor(domain.length(a) / support)) : int(std::floor((hi - lo) / support)) + 1;
        l.origin[a] = domain.periodic[a] ? domain.min[a] : lo;
        l.size[a] = domain.periodic[a] ? domain.length(a) / n : support;
        l.top[a] = l.origin[a] + n * l.size[a];
        l.cells *= std::size_t(n);
    }
    return l;
}

// The wall passes skip wall particles whose block of 3^D cells holds no fluid (cells_near of
// the fluid's positions) and, for no-slip, no fluid-seeing wall (dilate of cells_holding):
// every wall particle with such a particle within its support must be kept, and the far ones
// skipped, on open and periodic axes. cells_holding must flag exactly the cells of the flagged
// particles, and a flag must reach no further than the next cell.
void expect_cell_flags_cover_the_support(const Domain<3>& domain, unsigned seed) {
    const real support = 0.08f;
    const std::size_t walls = 1425, fluids = 75;  // 5 % fluid
    ParticleGroup wall = random_particles<3>(walls, domain, seed, "wall");
    ParticleGroup fluid = random_particles<3>(fluids, domain, seed + 100, "fluid", std::uint32_t(walls));
    CellGrid<3> wall_grid, fluid_grid;
    fluid_grid.build(fluid, support, domain);  // wraps the fluid into the domain, as Simulation::step does
    wall_grid.build(wall, support, domain);
    const Layout l = layout_of(wall, support, domain);
    ASSERT_EQ(wall_grid.cell_count(), l.cells);

    const VectorRef<3> xw = vector_field<3>(wall, "position"), xf = vector_field<3>(fluid, "position");
    const std::uint32_t* id = integer_field<std::uint32_t>(wall, "id");
    std::vector<char> flagged(walls, 0), expected_holding(wall_grid.cell_count(), 0);
    for (std::size_t i = 0; i < walls; ++i)
        if (id[i] % 37 == 0) { flagged[i] = 1; expected_holding[wall_grid.cell_of(xw[i])] = 1; }
    const std::vector<char> holding = wall_grid.cells_holding(flagged);
    EXPECT_EQ(holding, expected_holding);
    const std::vector<char> near_fluid = wall_grid.cells_near(xf, fluids), near_flagged = wall_grid.dilate(holding);

    // Whether y lies within the next cell of x along every axis (nearest image on periodic
    // axes); a fluid particle outside the walls' grid counts from the edge cell it falls into.
    auto within_next_cell = [&](const Vec<3>& x, const Vec<3>& y) {
        for (int a = 0; a < 3; ++a) {
            double d = std::abs(double(x[a]) - y[a]);
            if (domain.periodic[a]) d = std::min(d, domain.length(a) - d);
            const double outside = domain.periodic[a] ? 0.0 : std::max({0.0, l.origin[a] - y[a], y[a] - l.top[a]});
            if (d >= 2 * l.size[a] + outside) return false;
        }
        return true;
    };

    const auto fluid_neighbours = brute_force(wall, fluid, support, domain);
    const auto wall_neighbours = brute_force(wall, wall, support, domain);
    std::vector<std::size_t> index_of(walls);
    for (std::size_t i = 0; i < walls; ++i) index_of[id[i]] = i;
    std::size_t skipped = 0, skipped_flag = 0;
    for (std::size_t i = 0; i < walls; ++i) {
        bool flag_in_reach = false;
        for (const auto& [j, x_ij] : wall_neighbours[id[i]]) flag_in_reach = flag_in_reach || flagged[index_of[j]];
        const std::size_t cell = wall_grid.cell_of(xw[i]);
        EXPECT_TRUE(fluid_neighbours[id[i]].empty() || near_fluid[cell]) << "wall id " << id[i];
        EXPECT_TRUE(!flag_in_reach || near_flagged[cell]) << "wall id " << id[i];
        if (near_fluid[cell]) {
            bool close = false;
            for (std::size_t j = 0; j < fluids && !close; ++j) close = within_next_cell(xw[i], xf[j]);
            EXPECT_TRUE(close) << "wall id " << id[i] << " kept with no fluid in the next cells";
        }
        if (near_flagged[cell]) {
            bool close = false;
            for (std::size_t j = 0; j < walls && !close; ++j) close = flagged[j] && within_next_cell(xw[i], xw[j]);
            EXPECT_TRUE(close) << "wall id " << id[i] << " kept with no flagged wall in the next cells";
        }
        skipped += !near_fluid[cell];
        skipped_flag += !near_flagged[cell];
    }
    EXPECT_GT(skipped, walls / 10);
    EXPECT_GT(skipped_flag, walls / 10);
}

TEST(NeighbourGrid, CellsNearAndDilateCoverEverySupport) {
    expect_cell_flags_cover_the_support(unit_domain<3>({false, false, false}), 11);
    expect_cell_flags_cover_the_support(unit_domain<3>({true, false, true}), 12);
}

// CellGrid::build sorts the group it is built on. Every field gets values derived from its
// particle's id (position: random); after the sort the kept fields (state, half-step,
// property: FieldSpec::kept) must still carry their particle's values, while rates and derived
// fields, rebuilt every step before they are read, stay as they were at each index.
float stamp(std::size_t key, FieldId field, int component) { return float(key * 128 + field * 8 + std::size_t(component)); }

bool kept_role(FieldRole r) { return r == FieldRole::state || r == FieldRole::half_step || r == FieldRole::property; }

template <int D>
ParticleGroup stamped_group(unsigned seed) {
    ParticleGroup g = random_particles<D>(500, Domain<D>{}, seed);
    g.declare_integrated("velocity", D, "acceleration", true);
    g.declare_integrated("density", 1, "density_rate", true);
    g.declare({"mass", FieldType::f32, 1, FieldRole::property, true, ""});
    g.declare({"tag", FieldType::u8, 1, FieldRole::property, false, ""});
    g.declare({"pressure", FieldType::f32, 1, FieldRole::derived, true, ""});
    g.declare({"strain_rate", FieldType::f32, sym_size<D>, FieldRole::derived, false, ""});
    g.declare({"xsph_velocity", FieldType::f32, D, FieldRole::derived, false, ""});
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    for (FieldId f = 0; f < g.fields().size(); ++f) {
        const FieldSpec& s = g.spec(f);
        if (s.name == "position" || s.name == "id") continue;
        for (int k = 0; k < s.components; ++k)
            for (std::size_t i = 0; i < g.size(); ++i) {
                if (s.type == FieldType::u8) g.column(f, k).as<std::uint8_t>()[i] = std::uint8_t((id[i] * 7 + 3) % 251);
                else g.column(f, k).as<float>()[i] = stamp(id[i], f, k);
            }
    }
    return g;
}

template <int D>
void expect_fields_follow_id(const ParticleGroup& g, const std::vector<Vec<D>>& position_by_id) {
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    std::vector<int> seen(g.size(), 0);
    std::size_t kept = 0, rebuilt = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
        ASSERT_LT(id[i], g.size());
        ++seen[id[i]];
        EXPECT_EQ(vector_at<D>(g, "position", i), position_by_id[id[i]]);
    }
    for (FieldId f = 0; f < g.fields().size(); ++f) {
        const FieldSpec& s = g.spec(f);
        if (s.name == "position" || s.name == "id") continue;
        const bool follows = kept_role(s.role);
        ++(follows ? kept : rebuilt);
        for (int k = 0; k < s.components; ++k)
            for (std::size_t i = 0; i < g.size(); ++i) {
                const std::size_t key = follows ? id[i] : i;  // its particle, or its index
                if (s.type == FieldType::u8)
                    EXPECT_EQ(g.column(f, k).as<std::uint8_t>()[i], std::uint8_t((key * 7 + 3) % 251)) << s.name;
                else
                    EXPECT_EQ(g.column(f, k).as<float>()[i], stamp(key, f, k)) << s.name << "[" << k << "] at " << i;
            }
    }
    EXPECT_EQ(kept, 6u);     // velocity, velocity_half, density, density_half, mass, tag
    EXPECT_EQ(rebuilt, 5u);  // acceleration, density_rate, pressure, strain_rate, xsph_velocity
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; })) << "ids are not a permutation";
}

template <int D>
void expect_sort_keeps_fields_together() {
    const Domain<D> domain{};
    ParticleGroup g = stamped_group<D>(10 + D);
    std::vector<Vec<D>> position_by_id(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) position_by_id[i] = vector_at<D>(g, "position", i);
    CellGrid<D> grid;
    grid.build(g, 0.1f, domain);
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    std::size_t moved = 0;
    for (std::size_t i = 0; i < g.size(); ++i) moved += (id[i] != i);
    EXPECT_GT(moved, g.size() / 2);  // the sort really reordered
    expect_fields_follow_id(g, position_by_id);
    grid.build(g, 0.07f, domain);  // re-sorting a sorted group, with other cells
    expect_fields_follow_id(g, position_by_id);
}

TEST(NeighbourSort, KeptFieldsTravelWithTheirParticle2D) { expect_sort_keeps_fields_together<2>(); }
TEST(NeighbourSort, KeptFieldsTravelWithTheirParticle3D) { expect_sort_keeps_fields_together<3>(); }

}  // namespace
}  // namespace sphcast
