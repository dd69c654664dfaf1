#pragma once
// Analytic body-force-driven plane Poiseuille flow started from rest (Morris, Fox & Zhu
// 1997): plates at y = 0 and y = gap, no slip, body acceleration g along the plates.
// Written in the form that is positive for g > 0; the paper's is often transcribed with
// the opposite sign convention for the force.
#include <vector>

namespace sphcast {

// u(y, t) = g/(2 nu) y (gap - y)
//         - sum_{n<terms} 4 g gap^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y/gap) exp(-(2n+1)^2 pi^2 nu t/gap^2)
// Positive for g > 0. t < 0 or t = +infinity gives the steady profile.
// Throws InputError unless gap > 0, nu > 0 and terms >= 1.
double poiseuille_velocity(double y, double t, double gap, double nu, double g, int terms = 200);

// Steady centre-line velocity g gap^2 / (8 nu).
double poiseuille_peak(double gap, double nu, double g);

// sqrt(mean_i (u_i - u(y_i, t))^2) / poiseuille_peak: the profile error along a line
// across the channel. Throws InputError on mismatched sizes or an empty profile.
double profile_l2_error(const std::vector<double>& y, const std::vector<double>& u, double t,
                        double gap, double nu, double g);

}  // namespace sphcast
