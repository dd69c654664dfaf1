#pragma once
// The paper's inlet (Sec. 4.1.2). Upstream of the gate sit one row of inlet control particles
// and, behind it, rows of inlet virtual particles, all moving at the gate velocity. The virtual
// particles fill the kernel support of the fluid at the gate; the control particles also push
// the fluid with the Eq. 9 repulsion so it cannot flow back. When the control row reaches the
// control line (one row spacing on), it becomes a row of fluid particles with its velocity,
// density and pressure, and the whole inlet set steps back to its home position.
#include <cstddef>
#include <vector>

#include "sphcast/inlet/inlet_shape.hpp"
#include "sphcast/inlet/shot_profile.hpp"
#include "sphcast/core/particles.hpp"

namespace sphcast {

template <int D>
class Inlet {
public:
    // virtual_rows: rows of inlet virtual particles behind the control row, enough to fill
    // the kernel support (the number of wall layers).
    Inlet(InletShape<D> shape, ShotProfile profile, int virtual_rows, double rest_density);

    // Adds the control row and the virtual rows to the inlet group at their home positions,
    // upstream of the gate.
    void place(Particles<D>& p);
    // The id of its first particle: the set's ids run on from it.
    std::uint32_t first_id() const { return first_id_; }

    // Moves the inlet particles over [t, t + dt]; each time the control row has travelled one
    // row spacing, it is copied into a new fluid row and the inlet set steps back.
    // Returns the number of fluid particles added.
    std::size_t advance(Particles<D>& p, double t, double dt);

    const InletShape<D>& shape() const { return shape_; }
    const ShotProfile& profile() const { return profile_; }
    double particle_mass() const { return mass_; }
    // Mass and volume (at rest density) let in so far; per unit thickness in 2D.
    double injected_mass() const { return double(spawned_) * mass_; }
    double injected_volume() const { return double(spawned_) * shape_.particle_volume(); }
    std::size_t particles_spawned() const { return spawned_; }
    // Energy the spawned particles brought in: kinetic, and the first moment sum m x that
    // gives their potential energy -g . sum m x (an energy balance of the run needs both).
    double injected_kinetic_energy() const { return injected_kinetic_; }
    const Vec<D, double>& injected_mass_moment() const { return injected_moment_; }
    double travel() const { return travel_; }  // of the inlet set from home, in [0, row spacing)
    // Upstream extent of the inlet set from the gate: the feeding duct must be this long.
    double depth() const { return (double(virtual_rows_) + 1.5) * shape_.row_spacing; }

    // The moving state (travel, counts, sums, home positions) for checkpoints; a load throws
    // InputError if the saved inlet does not match this one's shape.
    template <class A>
    void archive(A& a) {
        const std::size_t rows = shape_.offsets.size() * std::size_t(virtual_rows_ + 1);  // as place() makes them
        a(home_);
        if constexpr (A::loading)
            if (home_.size() != rows)
                a.fail("an inlet of " + std::to_string(home_.size()) + " particles, this case has " + std::to_string(rows));
        a(first_id_);
        a(travel_);
        a(spawned_);
        a(injected_kinetic_);
        a(injected_moment_);
    }

private:
    void move_to_travel(Particles<D>& p, double velocity) const;
    std::size_t spawn_row(Particles<D>& p, double velocity);

    InletShape<D> shape_;
    ShotProfile profile_;
    int virtual_rows_;
    double rest_density_;
    double mass_;
    std::vector<Vec<D, double>> home_;  // by id - first_id_
    std::uint32_t first_id_ = 0;
    double travel_ = 0;
    std::size_t spawned_ = 0;
    double injected_kinetic_ = 0;
    Vec<D, double> injected_moment_{};
};

}  // namespace sphcast
