// Cell-grid neighbour search against brute force: the same neighbour set and pair vectors
// (minimum image on periodic axes), each pair once, and a sort that moves every field
// with its particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <utility>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/neighbours/cell_grid.hpp"
#include "sphcast/particles/particle_set.hpp"

namespace sphcast {
namespace {

// (neighbour id, x_ij) for one particle, sorted by id.
template <int D>
using NeighbourList = std::vector<std::pair<std::uint32_t, Vec<D>>>;

// N random fluid particles in [0, 1)^D; on periodic axes up to 5% of the domain outside
// it, so that build() has to wrap them.
template <int D>
ParticleSet<D> random_particles(std::size_t n, const Domain<D>& domain, unsigned seed) {
    std::mt19937 rng(seed);
    ParticleSet<D> p;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x;
        for (int a = 0; a < D; ++a) {
            const double lo = domain.periodic[a] ? domain.min[a] - 0.05 * domain.length(a) : 0.0;
            const double hi = domain.periodic[a] ? domain.max[a] + 0.05 * domain.length(a) : 1.0;
            x[a] = real(std::uniform_real_distribution<double>(lo, hi)(rng));
        }
        p.add(Kind::fluid, x, Vec<D>{}, 1, 1);
    }
    return p;
}

// Brute force over all pairs, with the same float operations as the grid: x_i - x_j, then
// plus or minus the domain length on a periodic axis where that is the nearer image.
template <int D>
std::vector<NeighbourList<D>> brute_force(const ParticleSet<D>& p, real support, const Domain<D>& domain) {
    std::vector<NeighbourList<D>> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j) {
            Vec<D> x_ij = p.position[i] - p.position[j];
            for (int a = 0; a < D; ++a) {
                if (!domain.periodic[a]) continue;
                const real len = real(domain.length(a));
                if (x_ij[a] > len / 2) x_ij[a] -= len;
                else if (x_ij[a] < -len / 2) x_ij[a] += len;
            }
            if (norm2(x_ij) < support * support) out[p.id[i]].emplace_back(p.id[j], x_ij);
        }
    for (auto& list : out) std::sort(list.begin(), list.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return out;
}

template <int D>
std::vector<NeighbourList<D>> from_grid(const ParticleSet<D>& p, const CellGrid<D>& grid) {
    std::vector<NeighbourList<D>> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        grid.for_each_neighbour(p, i, [&](std::size_t j, const Vec<D>& x_ij, real) { out[p.id[i]].emplace_back(p.id[j], x_ij); });
    for (auto& list : out) std::sort(list.begin(), list.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return out;
}

// Builds the grid on random particles and checks every particle's neighbour list.
template <int D>
void expect_same_as_brute_force(std::size_t n, real support, const Domain<D>& domain, unsigned seed,
                                const std::vector<Vec<D>>& extra = {}) {
    ParticleSet<D> p = random_particles<D>(n, domain, seed);
    for (const Vec<D>& x : extra) p.add(Kind::fluid, x, Vec<D>{}, 1, 1);
    const ParticleSet<D> before = p;
    CellGrid<D> grid;
    grid.build(p, support, domain);

    // Wrapped into [min, max) on periodic axes, moved by a whole domain length at most.
    for (std::size_t k = 0; k < p.size(); ++k)
        for (int a = 0; a < D; ++a) {
            const double moved = double(p.position[k][a]) - before.position[p.id[k]][a];
            if (!domain.periodic[a]) { EXPECT_EQ(moved, 0.0); continue; }
            EXPECT_GE(p.position[k][a], domain.min[a]);
            EXPECT_LT(p.position[k][a], domain.max[a]);
            EXPECT_NEAR(std::abs(moved), moved == 0 ? 0 : domain.length(a), 1e-6);
        }

    const auto expected = brute_force(p, support, domain), found = from_grid(p, grid);
    std::size_t pairs = 0;
    for (std::uint32_t id = 0; id < p.size(); ++id) {
        const auto& e = expected[id];
        const auto& f = found[id];
        pairs += e.size();
        ASSERT_EQ(f.size(), e.size()) << "particle id " << id;  // also catches a pair reported twice
        for (std::size_t k = 0; k < e.size(); ++k) {
            ASSERT_EQ(f[k].first, e[k].first) << "particle id " << id;
            for (int a = 0; a < D; ++a) EXPECT_EQ(f[k].second[a], e[k].second[a]) << "pair " << id << "-" << f[k].first;
        }
        ASSERT_TRUE(std::adjacent_find(f.begin(), f.end(), [](auto& a, auto& b) { return a.first == b.first; }) == f.end());
    }
    EXPECT_GT(pairs, 5 * p.size());  // the test is not vacuous: several neighbours per particle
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
    ParticleSet<2> p = random_particles<2>(50, d, 8);
    CellGrid<2> grid;
    EXPECT_THROW(grid.build(p, 0.1f, d), InputError);
}

// One particle far away must not blow up the cell count, and must not hide neighbours.
TEST(NeighbourGrid, FarOutlierKeepsCellCountBoundedAndResultsExact) {
    const std::vector<Vec<3>> outliers{Vec<3>{{1e4f, -3e3f, 0.5f}}, Vec<3>{{1e4f + 0.05f, -3e3f, 0.5f}}};
    expect_same_as_brute_force<3>(600, 0.15f, unit_domain<3>({false, false, false}), 9, outliers);
    ParticleSet<3> p = random_particles<3>(600, unit_domain<3>({false, false, false}), 9);
    for (const auto& x : outliers) p.add(Kind::fluid, x, Vec<3>{}, 1, 1);
    CellGrid<3> grid;
    grid.build(p, 0.15f, Domain<3>{});
    EXPECT_LE(grid.cell_count(), 8 * p.size() + 1024);
}

// The wall passes skip particles whose cell block holds no fluid (fluid_near) or no flagged
// particle (cells_near of cells_holding): every particle with such a particle within its
// support must be kept, and far ones must be skipped, on open and periodic axes.
void expect_cell_flags_cover_the_support(const Domain<3>& domain, unsigned seed) {
    ParticleSet<3> p = random_particles<3>(1500, domain, seed);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (std::uniform_int_distribution<int>(0, 19)(rng) != 0) p.kind[i] = Kind::wall;  // 5 % fluid
    const real support = 0.08f;
    CellGrid<3> grid;
    grid.build(p, support, domain);
    std::vector<char> flagged(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); i += 37) flagged[i] = 1;
    const std::vector<char> near_flagged = grid.cells_near(grid.cells_holding(flagged));
    const auto neighbours = brute_force(p, support, domain);
    std::vector<std::size_t> index_of(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) index_of[p.id[i]] = i;
    std::size_t skipped = 0, skipped_flag = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool fluid_in_reach = false, flag_in_reach = false;
        for (const auto& [id, x_ij] : neighbours[p.id[i]]) {
            fluid_in_reach = fluid_in_reach || is_fluid(p.kind[index_of[id]]);
            flag_in_reach = flag_in_reach || flagged[index_of[id]];
        }
        EXPECT_TRUE(!fluid_in_reach || grid.fluid_near(p, i)) << "particle " << i;
        EXPECT_TRUE(!flag_in_reach || near_flagged[grid.cell_of(p, i)]) << "particle " << i;
        skipped += !grid.fluid_near(p, i);
        skipped_flag += !near_flagged[grid.cell_of(p, i)];
    }
    EXPECT_GT(skipped, p.size() / 10);
    EXPECT_GT(skipped_flag, p.size() / 10);
}

TEST(NeighbourGrid, FluidNearAndCellsNearCoverEverySupport) {
    expect_cell_flags_cover_the_support(unit_domain<3>({false, false, false}), 11);
    expect_cell_flags_cover_the_support(unit_domain<3>({true, false, true}), 12);
}

// Every field gets a value derived from its particle's id; after the sort each particle
// must still carry its own values.
real stamp(std::uint32_t id, int field) { return real(id * 16 + field); }

template <int D>
void stamp_fields(ParticleSet<D>& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::uint32_t id = p.id[i];
        for (int a = 0; a < D; ++a) {
            p.velocity_half[i][a] = stamp(id, 1) + a;
            p.velocity[i][a] = stamp(id, 2) + a;
            p.acceleration[i][a] = stamp(id, 3) + a;
            p.xsph_velocity[i][a] = stamp(id, 4) + a;
        }
        for (int c = 0; c < sym_size<D>; ++c) p.strain_rate[i].c[c] = stamp(id, 5) + c;
        p.density_half[i] = stamp(id, 6);
        p.density[i] = stamp(id, 7);
        p.pressure[i] = stamp(id, 8);
        p.density_rate[i] = stamp(id, 9);
        p.mass[i] = stamp(id, 10);
        p.kind[i] = Kind(id % 4);
    }
}

template <int D>
void expect_fields_follow_id(const ParticleSet<D>& p, const std::vector<Vec<D>>& position_by_id) {
    std::vector<int> seen(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::uint32_t id = p.id[i];
        ASSERT_LT(id, p.size());
        ++seen[id];
        EXPECT_EQ(p.position[i], position_by_id[id]);
        for (int a = 0; a < D; ++a) {
            EXPECT_EQ(p.velocity_half[i][a], stamp(id, 1) + a);
            EXPECT_EQ(p.velocity[i][a], stamp(id, 2) + a);
            EXPECT_EQ(p.acceleration[i][a], stamp(id, 3) + a);
            EXPECT_EQ(p.xsph_velocity[i][a], stamp(id, 4) + a);
        }
        for (int c = 0; c < sym_size<D>; ++c) EXPECT_EQ(p.strain_rate[i].c[c], stamp(id, 5) + c);
        EXPECT_EQ(p.density_half[i], stamp(id, 6));
        EXPECT_EQ(p.density[i], stamp(id, 7));
        EXPECT_EQ(p.pressure[i], stamp(id, 8));
        EXPECT_EQ(p.density_rate[i], stamp(id, 9));
        EXPECT_EQ(p.mass[i], stamp(id, 10));
        EXPECT_EQ(p.kind[i], Kind(id % 4));
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; })) << "ids are not a permutation";
}

template <int D>
void expect_sort_keeps_fields_together() {
    const Domain<D> domain{};
    ParticleSet<D> p = random_particles<D>(500, domain, 10 + D);
    stamp_fields(p);
    std::vector<Vec<D>> position_by_id(p.position);
    CellGrid<D> grid;
    grid.build(p, 0.1f, domain);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < p.size(); ++i) moved += (p.id[i] != i);
    EXPECT_GT(moved, p.size() / 2);  // the sort really reordered
    expect_fields_follow_id(p, position_by_id);
    grid.build(p, 0.07f, domain);  // re-sorting a sorted set, with other cells
    expect_fields_follow_id(p, position_by_id);
}

TEST(NeighbourSort, EveryFieldStaysWithItsParticle2D) { expect_sort_keeps_fields_together<2>(); }
TEST(NeighbourSort, EveryFieldStaysWithItsParticle3D) { expect_sort_keeps_fields_together<3>(); }

}  // namespace
}  // namespace sphcast
