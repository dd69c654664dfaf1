#pragma once
// The shot profile: gate velocity over time. HPDC machines run a slow first phase (the
// plunger pushes the melt up to the gate) and a fast second phase (cavity filling); the case
// gives either a constant gate velocity or a piecewise-linear table, of gate velocity or of
// plunger velocity with the plunger and gate areas (continuity: v_gate A_gate = v_plunger A_plunger).
#include <vector>

namespace sphcast {

class ShotProfile {
public:
    // A constant gate velocity.
    static ShotProfile constant(double gate_velocity);
    // A table of (time, velocity); before the first point and after the last the end values hold.
    // velocity_scale turns the table's velocities into gate velocities (A_plunger / A_gate, or 1).
    static ShotProfile table(std::vector<double> times, std::vector<double> velocities, double velocity_scale = 1.0);

    double gate_velocity(double t) const;
    // Gate displacement between t0 and t1: the exact integral of the piecewise-linear profile,
    // so the injected volume does not depend on the time step.
    double displacement(double t0, double t1) const;
    double max_gate_velocity() const;

private:
    double integral_to(double t) const;  // displacement from the first table time to t

    std::vector<double> times_;
    std::vector<double> velocities_;  // gate velocities
};

}  // namespace sphcast
