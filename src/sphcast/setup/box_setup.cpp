#include "sphcast/setup/box_setup.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "sphcast/core/error.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/setup/memory_check.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

// Lattice of one box along one axis: n intervals of spacing `step` from lo to hi.
struct AxisLattice {
    double lo = 0, step = 1;
    int n = 0;
    double at(int k) const { return lo + step * k; }
};

AxisLattice lattice_along(double lo, double hi, double dp, int axis, const std::string& what) {
    const int n = int(std::lround((hi - lo) / dp));
    if (n < 1)
        throw InputError(what + ": extent along " + axis_name(axis) + " (" + std::to_string(hi - lo) +
                         " m) is less than one particle spacing; make the box larger or the spacing smaller");
    return {lo, (hi - lo) / n, n};
}

template <int D>
Vec<D> to_vec(const std::array<double, 3>& a) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = real(a[k]);
    return v;
}

template <int D>
Vec<D> lattice_point(const std::array<AxisLattice, D>& lat, const std::array<int, D>& k) {
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = real(lat[a].at(k[a]));
    return x;
}

// Calls f(k) for every integer lattice index vector in [lo, hi] per axis.
template <int D, typename F>
void for_each_index(const std::array<int, D>& lo, const std::array<int, D>& hi, F&& f) {
    std::array<int, D> k = lo;
    while (true) {
        f(k);
        int a = 0;
        while (a < D && ++k[a] > hi[a]) { k[a] = lo[a]; ++a; }
        if (a == D) return;
    }
}

// The particles of one group placed so far, hashed by cells of one spacing, to keep boxes (and
// wall planes) that touch or overlap from putting two particles in one place: a fluid pair
// never separates (the kernel's gradient vanishes at r = 0), and a shared face or wall would
// count its mass twice.
template <int D>
class PlacedParticles {
public:
    explicit PlacedParticles(double dp) : dp_(dp) {}
    // Whether x lies half a spacing or more from every particle an earlier box placed; if so,
    // it counts against the boxes after this one.
    bool claim(const Vec<D>& x) {
        if (taken(x)) return false;
        pending_.push_back(x);
        return true;
    }
    // The box is done (its own nodes never exclude each other).
    void next_box() {
        for (const Vec<D>& x : pending_) cells_[key(cell(x))].push_back(x);
        pending_.clear();
    }

private:
    // Whether a particle placed earlier lies within half a spacing of x.
    bool taken(const Vec<D>& x) const {
        const auto home = cell(x);
        for (int k = 0; k < (D == 2 ? 9 : 27); ++k) {
            auto c = home;
            for (int a = 0, r = k; a < D; ++a, r /= 3) c[a] += r % 3 - 1;
            const auto it = cells_.find(key(c));
            if (it == cells_.end()) continue;
            for (const Vec<D>& y : it->second)
                if (norm2(y - x) < real(0.25 * dp_ * dp_)) return true;
        }
        return false;
    }
    std::array<std::int64_t, D> cell(const Vec<D>& x) const {
        std::array<std::int64_t, D> c{};
        for (int a = 0; a < D; ++a) c[a] = std::int64_t(std::floor(double(x[a]) / dp_));
        return c;
    }
    static std::uint64_t key(const std::array<std::int64_t, D>& c) {
        std::uint64_t k = 0;
        for (int a = 0; a < D; ++a) k = k * 0x9E3779B97F4A7C15ull + std::uint64_t(c[a]);
        return k;
    }
    double dp_;
    std::unordered_map<std::uint64_t, std::vector<Vec<D>>> cells_;
    std::vector<Vec<D>> pending_;
};

// The lattice index range [lo, hi] of a wall box along each axis: the box's own nodes and, behind
// each closed face, rows - 1 more.
template <int D>
void wall_box_lattice(const WallBoxSpec& box, const Case& c, int rows, std::array<AxisLattice, D>& lat, std::array<int, D>& lo,
                      std::array<int, D>& hi) {
    const int behind = rows - 1;
    for (int a = 0; a < D; ++a) {
        lat[a] = lattice_along(box.min[a], box.max[a], c.spacing, a, "wall box");
        const bool periodic = c.periodic[a];
        lo[a] = periodic ? 0 : (face_open(box, a, -1) ? 0 : -behind);
        hi[a] = periodic ? lat[a].n - 1 : lat[a].n + (face_open(box, a, +1) ? 0 : behind);
    }
}

// Particles the boxes of a case make (the fluid before the nodes on walls are dropped),
// counted from the lattices without visiting them: a case too large for memory is refused
// at once.
template <int D>
ParticleEstimate box_particle_estimate(const Case& c, int rows, ParticleBytes per) {
    ParticleEstimate e;
    e.per = per;
    for (const auto& box : c.wall_boxes) {
        std::array<AxisLattice, D> lat;
        std::array<int, D> lo{}, hi{};
        wall_box_lattice<D>(box, c, rows, lat, lo, hi);
        double all = 1, inside = 1;  // nodes, and those behind no closed face
        for (int a = 0; a < D; ++a) {
            all *= double(hi[a] - lo[a] + 1);
            if (c.periodic[a]) { inside *= double(hi[a] - lo[a] + 1); continue; }
            const int from = face_open(box, a, -1) ? lo[a] : 1, to = face_open(box, a, +1) ? hi[a] : lat[a].n - 1;
            inside *= double(std::max(0, to - from + 1));
        }
        e.wall += all - inside;
    }
    for (const auto& plane : c.wall_planes) {
        double n = rows;
        for (int a = 0; a < D; ++a)
            if (a != plane.axis) n *= double(lattice_along(plane.min[a], plane.max[a], c.spacing, a, "wall plane").n + (c.periodic[a] ? 0 : 1));
        e.wall += n;
    }
    for (const auto& box : c.fluid_boxes) {
        double n = 1;
        for (int a = 0; a < D; ++a) n *= double(lattice_along(box.min[a], box.max[a], c.spacing, a, "fluid box").n + (c.periodic[a] ? 0 : 1));
        e.fluid += n;
    }
    return e;
}

// placed: the walls earlier boxes and planes placed (null with a single one); nodes within
// half a spacing of them are left out.
template <int D>
void add_wall_box(Particles<D>& p, const WallBoxSpec& box, const Case& c, int rows, real mass, PlacedParticles<D>* placed) {
    std::array<AxisLattice, D> lat;
    std::array<int, D> lo{}, hi{};
    wall_box_lattice<D>(box, c, rows, lat, lo, hi);
    for_each_index<D>(lo, hi, [&](const std::array<int, D>& k) {
        // A node is a wall node if it lies on or behind a closed face. Its normal points from
        // it to the nearest point of the box surface (on the surface: the faces' mean normal).
        bool wall = false;
        Vec<D> behind_dir{}, face_dir{};
        double depth2 = 0;
        for (int a = 0; a < D; ++a) {
            if (c.periodic[a]) continue;
            int beyond = -1, inward = 0;
            if (k[a] <= 0 && !face_open(box, a, -1)) { beyond = -k[a]; inward = 1; }
            else if (k[a] >= lat[a].n && !face_open(box, a, +1)) { beyond = k[a] - lat[a].n; inward = -1; }
            if (beyond < 0) continue;
            wall = true;
            face_dir[a] = real(inward);
            behind_dir[a] = real(inward * beyond);
            depth2 += std::pow(beyond * lat[a].step, 2);
        }
        if (!wall) return;
        const Vec<D> x = lattice_point<D>(lat, k);
        if (placed && !placed->claim(x)) return;
        const Vec<D> dir = depth2 > 0 ? behind_dir : face_dir;
        add_wall_particle<D>(p, x, mass, real(c.density), dir * (1 / norm(dir)), real(std::sqrt(depth2)));
    });
    if (placed) placed->next_box();
}

template <int D>
void add_wall_plane(Particles<D>& p, const WallPlaneSpec& plane, const Case& c, int rows, real mass, PlacedParticles<D>* placed) {
    const Vec<D> normal = Vec<D>::unit(plane.axis) * real(plane.fluid_side);
    std::array<AxisLattice, D> lat;
    std::array<int, D> lo{}, hi{};
    for (int a = 0; a < D; ++a) {
        if (a == plane.axis) {
            lat[a] = {plane.position, -plane.fluid_side * c.spacing, rows - 1};
            hi[a] = rows - 1;
            continue;
        }
        lat[a] = lattice_along(plane.min[a], plane.max[a], c.spacing, a, "wall plane");
        hi[a] = c.periodic[a] ? lat[a].n - 1 : lat[a].n;
    }
    for_each_index<D>(lo, hi, [&](const std::array<int, D>& k) {
        const Vec<D> x = lattice_point<D>(lat, k);
        if (placed && !placed->claim(x)) return;
        add_wall_particle<D>(p, x, mass, real(c.density), normal, real(k[plane.axis] * c.spacing));
    });
    if (placed) placed->next_box();
}

// A box's lattice nodes, less those within half a spacing of fluid an earlier box placed
// (placed: null with a single box).
template <int D>
void add_fluid_box(Particles<D>& p, const FluidBoxSpec& box, const Case& c, real mass, PlacedParticles<D>* placed) {
    std::array<AxisLattice, D> lat;
    std::array<int, D> lo{}, hi{};
    for (int a = 0; a < D; ++a) {
        lat[a] = lattice_along(box.min[a], box.max[a], c.spacing, a, "fluid box");
        hi[a] = c.periodic[a] ? lat[a].n - 1 : lat[a].n;
    }
    const Vec<D> v = to_vec<D>(box.velocity);
    for_each_index<D>(lo, hi, [&](const std::array<int, D>& k) {
        const Vec<D> x = lattice_point<D>(lat, k);
        if (placed && !placed->claim(x)) return;
        add_fluid_particle<D>(p, x, v, mass, real(c.density));
    });
    if (placed) placed->next_box();
}

// Removes fluid particles that sit within 3/4 dp of a wall particle. The walls' grid has the
// run's cells (one kernel support): cells of 3/4 dp would cost up to 32 bytes per wall
// particle in cell starts, the set-up's largest transient.
template <int D>
void drop_fluid_on_walls(Particles<D>& p, const Case& c, const Domain<D>& domain) {
    const real reach2 = real(0.5625 * c.spacing * c.spacing);
    CellGrid<D> walls;
    walls.build(p.wall, real(2 * c.h()), domain);
    const VectorRef<D> wx = vector_field<D>(p.wall, "position"), fx = vector_field<D>(p.fluid, "position");
    std::vector<char> drop(p.fluid.size(), 0);
    for (std::size_t i = 0; i < p.fluid.size(); ++i)
        walls.for_each_neighbour(wx, fx[i], [&](std::size_t, const Vec<D>&, real r2) { drop[i] |= r2 < reach2; });
    p.fluid.erase_flagged(drop);
}

// Hydrostatic initial density: p = rho0 |g| (surface - height), surface half a spacing above
// the highest particle of the fluid, inverted through Eq. 8. Gravity along a periodic axis
// drives a flow and builds no hydrostatic pressure.
template <int D>
void set_hydrostatic_density(ParticleGroup& fluid, const Case& c) {
    Vec<D, double> g;
    double g_norm = 0;
    for (int a = 0; a < D; ++a) { g[a] = c.periodic[a] ? 0.0 : c.gravity[a]; g_norm += g[a] * g[a]; }
    g_norm = std::sqrt(g_norm);
    if (g_norm == 0) return;
    auto height = [&](const Vec<D>& x) {
        double s = 0;
        for (int a = 0; a < D; ++a) s -= g[a] / g_norm * x[a];
        return s;
    };
    const VectorRef<D> x = vector_field<D>(fluid, "position");
    double surface = -1e300;
    for (std::size_t i = 0; i < fluid.size(); ++i) surface = std::max(surface, height(x[i]));
    surface += 0.5 * c.spacing;
    const TaitEquationOfState eos(real(c.density), real(c.c0()), real(c.gamma));
    const ScalarRef rho = fluid.scalar("density"), rho_half = fluid.scalar("density_half"), pressure = fluid.scalar("pressure");
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        rho[i] = rho_half[i] = eos.density_for_pressure(real(c.density * g_norm * (surface - height(x[i]))));
        pressure[i] = eos.tait_pressure(rho[i]);
    }
}

}  // namespace

bool face_open(const WallBoxSpec& box, int axis, int side) {
    const std::string name = std::string(side < 0 ? "-" : "+") + axis_name(axis);
    for (const auto& f : box.open)
        if (f == name) return true;
    return false;
}

int wall_layer_count(const Case& c) {
    if (c.wall_layers > 0) return c.wall_layers;
    return int(std::ceil(2.0 * c.smoothing_ratio - 1e-9));  // rows 0..-(n-1) dp reach 2h past the first fluid row
}

int die_wall_layer_count(const Case& c) {
    const int rows = wall_layer_count(c);
    const ThermalSpec& t = c.thermal;
    if (!t.enabled || t.heat_transfer_coefficient > 0) return rows;
    const double alpha = t.die_conductivity / (t.die_density * t.die_specific_heat);
    const double depth = 3 * std::sqrt(alpha * std::max(0.0, c.end_time - c.start_time));
    return std::max(rows, 1 + int(std::ceil(depth / c.spacing - 1e-9)));
}

template <int D>
Domain<D> domain_of(const Case& c) {
    Domain<D> d;
    for (int a = 0; a < D; ++a) {
        d.periodic[a] = c.periodic[a];
        d.min[a] = c.domain_min[a];
        d.max[a] = c.domain_max[a];
    }
    return d;
}

template <int D>
Setup<D> build_box_setup(const Case& c, bool particles) {
    const real mass = real(c.density * std::pow(c.spacing, D));
    const int rows = die_wall_layer_count(c);
    Setup<D> s{make_particles<D>(solver_config_of(c)), domain_of<D>(c)};
    if (!particles) return s;
    Particles<D>& p = s.particles;
    const ParticleEstimate e = box_particle_estimate<D>(c, rows, bytes_per_particle(p));
    check_fits_in_memory(e, c.spacing, D, c.source_file, "the case");
    p.wall.reserve(std::size_t(e.wall));
    p.fluid.reserve(std::size_t(e.fluid));
    std::optional<PlacedParticles<D>> walls;
    if (c.wall_boxes.size() + c.wall_planes.size() > 1) walls.emplace(c.spacing);
    for (const auto& box : c.wall_boxes) add_wall_box(p, box, c, rows, mass, walls ? &*walls : nullptr);
    for (const auto& plane : c.wall_planes) add_wall_plane(p, plane, c, rows, mass, walls ? &*walls : nullptr);
    walls.reset();
    std::optional<PlacedParticles<D>> placed;
    if (c.fluid_boxes.size() > 1) placed.emplace(c.spacing);
    for (const auto& box : c.fluid_boxes) add_fluid_box(p, box, c, mass, placed ? &*placed : nullptr);
    drop_fluid_on_walls(p, c, s.domain);
    if (p.fluid.empty() && !c.fluid_boxes.empty())
        throw InputError(c.source_file + ": the case has no fluid particles: every fluid box lies on walls; "
                         "check geometry.fluid_boxes against geometry.wall_boxes");
    set_hydrostatic_density<D>(p.fluid, c);
    return s;
}

template Setup<2> build_box_setup<2>(const Case&, bool);
template Setup<3> build_box_setup<3>(const Case&, bool);
template Domain<2> domain_of<2>(const Case&);
template Domain<3> domain_of<3>(const Case&);

}  // namespace sphcast
