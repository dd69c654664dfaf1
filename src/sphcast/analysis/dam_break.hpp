#pragma once
// Dam-break (collapsing column) front: detection in a particle set and comparison with
// Martin & Moyce (1952), n^2 = 2, whose table is cases/data/martin_moyce_n2_front.csv.
// Dimensionless variables: T = t sqrt(2 g / a), Z = z / a for a column of base width a.
#include <span>
#include <string>
#include <vector>

#include "sphcast/core/particle_group.hpp"

namespace sphcast {

// Front rule, lengths in particle spacings.
inline constexpr double front_neighbour_radius = 1.5;
inline constexpr int front_min_neighbours = 3;
inline constexpr double front_layer_height = 10.0;

// Largest x (axis 0) among the centres of fluid particles that are attached to the floor:
//  - in the lower layer: 0 <= x[up_axis] - floor_y < front_layer_height * spacing, and
//  - not spray: at least front_min_neighbours other fluid particles (at any height) lie
//    within front_neighbour_radius * spacing.
// A particle centre is returned, not centre + spacing/2, in the units of the positions.
// In 2D a film one particle thick has only 2 such neighbours and does not count.
// Returns NaN when no particle qualifies (no fluid yet). O(N log N) with a hashed cell grid.
// Throws InputError unless spacing > 0 and 0 < up_axis < D.
template <int D>
double dam_break_front(const ParticleGroup& fluid, double spacing, double floor_y, int up_axis = D - 1);

// The front over particles spread across processes, without gathering them all: each
// process's own front is a lower bound x_from of the whole set's (a particle with enough
// neighbours here has them there too), and the rule at or beyond x_from reads only the lower
// layer's particles within front_neighbour_radius behind it. dam_break_front_neighbourhood
// lists those (their positions, D values each); dam_break_front_of applies the rule to such a
// list concatenated from every process: the whole set's front, bit for bit, if it lies at or
// beyond x_from (-infinity: every layer particle is listed).
template <int D>
std::vector<double> dam_break_front_neighbourhood(const ParticleGroup& fluid, double spacing, double floor_y, double x_from,
                                                  int up_axis = D - 1);
template <int D>
double dam_break_front_of(std::span<const double> points, double spacing, double floor_y, int up_axis = D - 1);

struct FrontSample {
    double T, Z;
};

struct FrontMetrics {
    double speed_sim;    // dZ/dT, least squares over t_fit_lo <= T <= t_fit_hi
    double speed_exp;
    double speed_error;  // (speed_sim - speed_exp) / speed_exp
    double raw_rms;      // RMS of (Z_sim - Z_exp) / Z_exp over the compared rows, no shift
    double raw_max;      // largest |relative error|, no shift
    double best_shift;   // dT in [0, 0.4] minimising the RMS of Z_sim(T - dT) against Z_exp(T)
    double shifted_rms;  // that minimum
    int points;          // experimental rows compared
};

// Compares a simulated front history with the experiment. `sim` must have strictly
// increasing T; Z_sim is interpolated linearly. The compared rows are the experimental
// ones with 0 < T <= t_max (the T = 0 row is the initial condition, not a measurement)
// that the simulated T range covers. The shift models the experiment's late start: a
// positive dT means the experiment lags. dT is scanned in steps of 0.001 up to 0.4 or
// up to the largest value for which every Z_sim(T - dT) is still covered, whichever is
// smaller. Throws InputError if no row is covered or a speed fit has fewer than 2 points.
inline constexpr double front_fit_from = 1.4, front_fit_to = 3.0;  // the speed fit's window in T
FrontMetrics compare_front(const std::vector<FrontSample>& sim, const std::vector<FrontSample>& experiment,
                           double t_fit_lo = front_fit_from, double t_fit_hi = front_fit_to, double t_max = front_fit_to);

// Reads a "T,Z" CSV with that header line and strictly increasing T. Blank lines are
// skipped. Throws InputError naming the file and line on unreadable or bad content.
std::vector<FrontSample> read_front_csv(const std::string& path);
// The same for any two named columns, e.g. the height data "tau,H" (held as T and Z).
std::vector<FrontSample> read_two_column_csv(const std::string& path, const std::string& first, const std::string& second);

// The residual height of the column at the back wall (Martin & Moyce's h): the top of the
// fluid in the first column of particles from the wall at back_x, from the floor at floor_y
// (a particle's top is half a spacing above its centre). NaN without fluid there.
template <int D>
double dam_break_height(const ParticleGroup& fluid, double spacing, double back_x, double floor_y, int up_axis = D - 1);

struct HeightMetrics {
    double rms;  // RMS of (H_sim - H_exp) / H_exp over the experimental rows the run covers
    double max;  // largest |relative error|
    int points;
};

// Compares a simulated height history H(tau) (as T, Z) with the experiment's, unshifted.
HeightMetrics compare_height(const std::vector<FrontSample>& sim, const std::vector<FrontSample>& experiment);

}  // namespace sphcast
