#pragma once
// Particle data as a structure of arrays: one std::vector per field, all of length size().
// The cell grid reorders every field together (see neighbours/cell_grid.hpp), so
// neighbours are close in memory and gather loops stream through the arrays.
#include <cstdint>
#include <vector>

#include "sphcast/core/vec.hpp"

namespace sphcast {

enum class Kind : std::uint8_t {
    fluid = 0,          // moves with the flow
    wall = 1,           // fixed Lennard-Jones wall particle, Eq. 9
    inlet_virtual = 2,  // moves at the inlet velocity, takes part in SPH sums (Sec. 4.1.2)
    inlet_control = 3,  // inlet particles that push the fluid with Eq. 9 (Sec. 4.1.2)
};

inline bool is_fluid(Kind k) { return k == Kind::fluid; }
inline bool is_wall(Kind k) { return k == Kind::wall; }
inline bool is_inlet(Kind k) { return k == Kind::inlet_virtual || k == Kind::inlet_control; }
// Kinds whose density enters the SPH sums of the fluid (Eq. 5, Eq. 6, Eq. 16): the inlet
// particles stand in for the melt upstream of the gate, so they count as fluid there.
inline bool takes_part_in_density(Kind k) { return k == Kind::fluid || is_inlet(k); }

template <int D>
struct ParticleSet {
    using V = Vec<D>;

    // Leapfrog state (Eqs. 10-12): positions at t, velocity and density at t - dt/2.
    std::vector<V> position;
    std::vector<V> velocity_half;
    std::vector<real> density_half;

    // Predicted state at t (Eq. 11) on which the rates are evaluated.
    std::vector<V> velocity;
    std::vector<real> density;
    std::vector<real> pressure;

    // Rates at t.
    std::vector<V> acceleration;       // dv/dt, Eq. 6 (+ Eq. 9 walls)
    std::vector<real> density_rate;    // drho/dt, Eq. 5
    std::vector<V> xsph_velocity;      // the XSPH correction of dr/dt, Eq. 21
    std::vector<SymTensor<D>> strain_rate;  // shear strain rate tensor epsilon^{ab}

    std::vector<real> mass;
    std::vector<Kind> kind;
    // Wall geometry, zero for other kinds: the unit normal of the wall surface pointing into
    // the fluid, and how far behind that surface the particle sits (0 on the surface).
    // No-slip walls extrapolate the fluid velocity with them (physics/no_slip.hpp).
    std::vector<V> wall_normal;
    std::vector<real> wall_depth;
    std::vector<std::uint32_t> id;  // stable identity across the cell sort, never reused
    std::uint32_t next_id = 0;

    std::size_t size() const { return position.size(); }

    // Appends one particle at rest-state density; returns its index.
    std::size_t add(Kind k, const V& x, const V& v, real m, real rho, const V& normal = V{}, real depth = 0) {
        position.push_back(x);
        velocity_half.push_back(v);
        density_half.push_back(rho);
        velocity.push_back(v);
        density.push_back(rho);
        pressure.push_back(0);
        acceleration.push_back(V::zero());
        density_rate.push_back(0);
        xsph_velocity.push_back(V::zero());
        strain_rate.push_back(SymTensor<D>{});
        mass.push_back(m);
        kind.push_back(k);
        wall_normal.push_back(normal);
        wall_depth.push_back(depth);
        id.push_back(next_id++);
        return position.size() - 1;
    }

    // Removes the particles whose flag is set, keeping the order of the others.
    void erase_flagged(const std::vector<char>& flagged) {
        for_each_field([&](auto& field) {
            std::size_t out = 0;
            for (std::size_t i = 0; i < field.size(); ++i)
                if (!flagged[i]) field[out++] = field[i];
            field.resize(out);
        });
    }

    std::size_t count(Kind k) const {
        std::size_t n = 0;
        for (Kind q : kind) n += (q == k);
        return n;
    }

    // Calls f(field) for every per-particle field, so reordering and resizing stay in one place.
    template <typename F>
    void for_each_field(F&& f) { fields_of(*this, f); }
    template <typename F>
    void for_each_field(F&& f) const { fields_of(*this, f); }

    // Bytes held per particle by the fields above (capacity, not just size).
    std::size_t bytes() {
        std::size_t b = 0;
        for_each_field([&](auto& v) { b += v.capacity() * sizeof(v[0]); });
        return b;
    }

private:
    template <typename Self, typename F>
    static void fields_of(Self& s, F& f) {
        f(s.position); f(s.velocity_half); f(s.density_half); f(s.velocity); f(s.density); f(s.pressure);
        f(s.acceleration); f(s.density_rate); f(s.xsph_velocity); f(s.strain_rate);
        f(s.mass); f(s.kind); f(s.wall_normal); f(s.wall_depth); f(s.id);
    }
};

}  // namespace sphcast
