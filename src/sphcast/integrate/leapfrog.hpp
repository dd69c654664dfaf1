#pragma once
// Leapfrog time integration, Eqs. 10-12, with a variable time step, over every state field a
// group declares with a rate (core/particle_group.hpp): velocity and density of the melt
// today, a temperature tomorrow, with no change here.
//
// Each integrated field Q keeps Q_half at t - dt/2 and Q at t. After the rates at t are summed
// and dt is known, advance() takes Q_half across t (Eq. 12; Eq. 10 on the first step, from the
// initial state that Q_half holds at t0), moves the particles with the new half-step velocity,
// the XSPH correction (Eq. 21) and the shifting velocity (physics/particle_shifting.hpp), and
// predicts Q at t + dt from the same rates (Eq. 11, which the paper evaluates at the start of
// the next step; the same numbers, one loop fewer).
#include <cstddef>
#include <vector>

#include "sphcast/core/particle_group.hpp"
#include "sphcast/exec/parallel_for.hpp"

namespace sphcast {

template <int D>
void leapfrog_advance(ParticleGroup& g, double dt_prev, double dt) {
    const real kick = real(dt_prev > 0 ? 0.5 * (dt_prev + dt) : 0.5 * dt);
    const real half = real(0.5 * dt);
    struct Integrated { float *q, *q_half; const float* rate; };
    std::vector<Integrated> fields;
    for (FieldId f = 0; f < g.fields().size(); ++f) {
        const FieldSpec& s = g.spec(f);
        if (s.role != FieldRole::state || s.rate.empty()) continue;
        const FieldId h = g.id(s.name + "_half"), r = g.id(s.rate);
        for (int k = 0; k < s.components; ++k)
            fields.push_back({g.column(f, k).as<float>(), g.column(h, k).as<float>(), g.column(r, k).as<float>()});
    }
    const bool moves = g.has("velocity_half");
    if (fields.empty() && !moves) return;
    VectorRef<D> x, v_half, xsph, shift;
    if (moves) {
        x = vector_field<D>(g, "position");
        v_half = vector_field<D>(g, "velocity_half");
        if (g.has("xsph_velocity")) xsph = vector_field<D>(g, "xsph_velocity");
        if (g.has("shifting_velocity")) shift = vector_field<D>(g, "shifting_velocity");
    }
    const real drift = real(dt);
    const auto or_zero = [](const VectorRef<D>& u, int a, std::size_t i) { return u.c[a] ? u.c[a][i] : real(0); };
    for_each_particle(g.size(), [&](std::size_t i) {
        for (const Integrated& q : fields) {
            q.q_half[i] += kick * q.rate[i];            // Eqs. 10, 12
            q.q[i] = q.q_half[i] + half * q.rate[i];   // Eq. 11, for the next step
        }
        if (!moves) return;
        for (int a = 0; a < D; ++a)                  // Eqs. 10, 12 and 21, and particle shifting
            x.c[a][i] += (v_half.c[a][i] + or_zero(xsph, a, i) + or_zero(shift, a, i)) * drift;
    });
}

}  // namespace sphcast
