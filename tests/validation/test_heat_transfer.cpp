// Heat transfer and solidification (issue 15) against analytic solutions, on particles at rest:
// a periodic strip of melt (and of die) one spacing apart, so the flow's terms are all zero and
// only the thermal ones act (checked: the particles do not move).
//   1. Conduction in a slab, T = sin(pi x / L) exp(-pi^2 alpha t / L^2).
//   2. Melt against a conducting die (Carslaw & Jaeger): the interface temperature and the flux.
//   3. One-phase Stefan problem: the solid front s = 2 lambda sqrt(alpha t).
//   4. Energy: the total enthalpy of melt and die stays constant while the melt freezes.
//   5. A die held behind an interface coefficient h_c: lumped cooling of a thin melt layer; and
//      the fluidity test, melt driven into a thin strip until its front freezes (Flemings).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/heat_transfer.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

struct Strip {
    double dp = 0;
    int melt = 0, die = 0, across = 8;  // particles along x (melt, then die) and along y
    double length() const { return (melt + die) * dp; }
};

// Melt at rest at rho0 on x in (0, melt dp), die in (melt dp, (melt + die) dp); periodic in x
// and y, so the two meet at x = melt dp and at x = 0.
SolverConfig strip_config(const Strip& s, double rho0) {
    SolverConfig c;
    c.spacing = s.dp;
    c.h = double(real(1.3 * s.dp));
    c.rest_density = rho0;
    c.sound_speed = 1;
    c.viscosity = 0;
    c.mls = false;
    c.xsph_epsilon = 0;
    c.gravity = {0, 0, 0};
    c.lj = {real(1e-6), real(s.dp), 12, 4};
    c.thermal.enabled = true;
    return c;
}

Simulation<2> strip_run(const SolverConfig& c, const Strip& s) {
    Particles<2> p = make_particles<2>(c);
    const real m = real(c.rest_density * s.dp * s.dp);
    for (int i = 0; i < s.melt + s.die; ++i)
        for (int j = 0; j < s.across; ++j) {
            const Vec<2> x{{real((i + 0.5) * s.dp), real((j + 0.5) * s.dp)}};
            // a die column's depth behind the nearer of its two faces
            const real depth = real(std::min(i - s.melt, s.melt + s.die - 1 - i) * s.dp);
            if (i < s.melt) add_fluid_particle<2>(p, x, Vec<2>{}, m, real(c.rest_density));
            else add_wall_particle<2>(p, x, m, real(c.rest_density), Vec<2>{{-1, 0}}, depth);
        }
    Domain<2> d;
    d.periodic = {true, true};
    d.max = {s.length(), s.across * s.dp};
    return Simulation<2>(c, std::move(p), d);
}

void run_to(Simulation<2>& sim, double t) {
    while (sim.time() < t * (1 - 1e-12)) sim.step(t);
}

double largest_speed(const ParticleGroup& f) {
    double v = 0;
    for (std::size_t i = 0; i < f.size(); ++i) v = std::max(v, double(norm(vector_at<2>(f, "velocity", i))));
    return v;
}

// --- 1. Slab ---------------------------------------------------------------------------------
// T = sin(pi x / L) on a periodic strip of length 2L decays as exp(-pi^2 alpha t / L^2); the
// amplitude is the projection of T on the mode (the temperature at x = L/2 in the analytic
// solution). alpha = k / (rho c_p) = 1e-3 m^2/s, L = 0.1 m.
double slab_amplitude_error(int per_length, double fourier, double* amplitude = nullptr) {
    const double L = 0.1;
    Strip s{L / per_length, 2 * per_length, 0};
    SolverConfig c = strip_config(s, 1000);
    c.thermal.melt = {1.0, -1e9, -1e9, 0.0};  // c_p = 1, always liquid, no latent heat
    c.thermal.melt_conductivity = 1.0;
    c.thermal.pour_temperature = 0;
    Simulation<2> sim = strip_run(c, s);
    ParticleGroup& f = sim.particles().fluid;
    const VectorRef<2> x = vector_field<2>(f, "position");
    for (std::size_t i = 0; i < f.size(); ++i)  // enthalpy relative to the pour temperature, 0
        f.scalar("enthalpy")[i] = f.scalar("enthalpy_half")[i] = real(std::sin(M_PI * x.c[0][i] / L));
    const double alpha = 1e-3;
    run_to(sim, fourier * L * L / alpha);
    double num = 0, den = 0;
    const float* e = f.scalar_data("enthalpy");
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double mode = std::sin(M_PI * x.c[0][i] / L);
        num += melt_temperature(c.thermal, e[i]) * mode;
        den += mode * mode;
    }
    EXPECT_LT(largest_speed(f), 1e-9);
    const double a = num / den, exact = std::exp(-M_PI * M_PI * fourier);
    if (amplitude) *amplitude = a;
    return (a - exact) / exact;
}

TEST(HeatTransfer, SlabCentreTemperatureDecaysAsTheAnalyticMode) {
    double a05 = 0, a10 = 0;
    const double e05 = slab_amplitude_error(40, 0.05, &a05), e10 = slab_amplitude_error(40, 0.1, &a10);
    std::printf("slab L/dp = 40: centre %.4f at alpha t/L^2 = 0.05 (exact 0.6105, %+.3f %%), %.4f at 0.1 (exact 0.3727, %+.3f %%)\n",
                a05, 100 * e05, a10, 100 * e10);
    EXPECT_LT(std::abs(e05), 0.01);
    EXPECT_LT(std::abs(e10), 0.01);
}

TEST(HeatTransfer, SlabConvergesAtSecondOrder) {
    const double e10 = slab_amplitude_error(10, 0.1), e20 = slab_amplitude_error(20, 0.1), e40 = slab_amplitude_error(40, 0.1);
    const double order = std::log2(std::abs(e20) / std::abs(e40)), coarse = std::log2(std::abs(e10) / std::abs(e20));
    std::printf("slab at alpha t/L^2 = 0.1: error %+.4f %% (L/dp 10), %+.4f %% (20), %+.4f %% (40); order %.2f, %.2f\n",
                100 * e10, 100 * e20, 100 * e40, coarse, order);
    EXPECT_GT(order, 1.7);
    EXPECT_LT(order, 2.5);
}

// --- 2-4. Melt against a conducting die ------------------------------------------------------
// Melt at 700 degC (k 95, rho 2380, c_p 1080) against steel at 200 degC (k 28, rho 7800,
// c_p 460), each 40 mm long at dp = 0.5 mm: semi-infinite for t <= 0.5 s (sqrt(alpha t) <= 4.3 mm).
// Carslaw & Jaeger: T_c = (e1 T1 + e2 T2) / (e1 + e2), e = sqrt(k rho c_p), constant in time,
// and q = (T1 - T2) / (sqrt(pi t) (1/e1 + 1/e2)) through each interface.
struct Contact {
    double k1 = 95, rho1 = 2380, c1 = 1080, T1 = 700;
    double k2 = 28, rho2 = 7800, c2 = 460, T2 = 200;
    double e1() const { return std::sqrt(k1 * rho1 * c1); }
    double e2() const { return std::sqrt(k2 * rho2 * c2); }
    double interface() const { return (e1() * T1 + e2() * T2) / (e1() + e2()); }
    // Heat through an interface per unit area from 0 to t: the integral of q.
    double heat(double t) const { return 2 * (T1 - T2) * std::sqrt(t / M_PI) / (1 / e1() + 1 / e2()); }
};

SolverConfig contact_config(const Strip& s, const Contact& k, double solidus, double liquidus, double latent) {
    SolverConfig c = strip_config(s, k.rho1);
    c.thermal = {.enabled = true, .melt = {k.c1, solidus, liquidus, latent}, .melt_conductivity = k.k1,
                 .pour_temperature = k.T1, .die_temperature = k.T2, .die_density = k.rho2, .die_specific_heat = k.c2,
                 .die_conductivity = k.k2};
    return c;
}

// The mean temperature of each column of particles along x, melt then die.
std::vector<double> column_temperatures(const Simulation<2>& sim, const Strip& s) {
    std::vector<double> sum(s.melt + s.die, 0.0);
    const ThermalConfig& t = sim.config().thermal;
    for (const ParticleGroup* g : {&sim.particles().fluid, &sim.particles().wall}) {
        const bool melt = g == &sim.particles().fluid;
        const float* e = g->scalar_data("enthalpy");
        for (std::size_t i = 0; i < g->size(); ++i) {
            const int column = int(vector_at<2>(*g, "position", i)[0] / s.dp);
            sum[column] += (melt ? melt_temperature(t, e[i]) : die_temperature(t, e[i])) / s.across;
        }
    }
    return sum;
}

// The interface temperature at x = melt dp, extrapolated linearly from the two columns on each
// side and averaged.
double interface_temperature(const std::vector<double>& T, const Strip& s) {
    const int m = s.melt;
    const double melt_side = 1.5 * T[m - 1] - 0.5 * T[m - 2], die_side = 1.5 * T[m] - 0.5 * T[m + 1];
    return 0.5 * (melt_side + die_side);
}

// The enthalpy of the die, and of the melt, per unit area of one interface [J/m^2] (2D: per
// unit depth, over the strip's width; two interfaces).
double die_heat(const Simulation<2>& sim, const Strip& s) {
    const ParticleGroup& w = sim.particles().wall;
    const float* e = w.scalar_data("enthalpy");
    const float* v = w.scalar_data("volume");
    double sum = 0;
    for (std::size_t i = 0; i < w.size(); ++i) sum += double(sim.config().thermal.die_density) * v[i] * e[i];
    return sum / (2 * s.across * s.dp);
}
double melt_heat(const Simulation<2>& sim, const Strip& s) {
    const ParticleGroup& f = sim.particles().fluid;
    const float* e = f.scalar_data("enthalpy");
    const float* m = f.scalar_data("mass");
    double sum = 0;
    for (std::size_t i = 0; i < f.size(); ++i) sum += double(m[i]) * e[i];
    return sum / (2 * s.across * s.dp);
}

TEST(HeatTransfer, MeltAgainstASteelDieHoldsTheCarslawJaegerInterface) {
    const Contact k;
    const Strip s{0.5e-3, 80, 80};
    Simulation<2> sim = strip_run(contact_config(s, k, -1e9, -1e9, 0), s);  // no freezing here
    const double exact = k.interface();
    double heat_early = 0;
    for (double t : {0.1, 0.5}) {
        run_to(sim, t);
        const double Tc = interface_temperature(column_temperatures(sim, s), s);
        std::printf("t = %.1f s: interface %.1f degC (Carslaw & Jaeger %.1f), error %+.2f %% of T1 - T2\n", t, Tc, exact,
                    100 * (Tc - exact) / (k.T1 - k.T2));
        EXPECT_LT(std::abs(Tc - exact), 0.02 * (k.T1 - k.T2));
        if (t == 0.1) heat_early = die_heat(sim, s);
    }
    // The mean flux between 0.1 and 0.5 s: the heat the die took over that window.
    const double q = (die_heat(sim, s) - heat_early) / 0.4, q_exact = (k.heat(0.5) - k.heat(0.1)) / 0.4;
    std::printf("mean flux 0.1-0.5 s: %.4g W/m^2 (exact %.4g), %+.2f %%\n", q, q_exact, 100 * (q / q_exact - 1));
    EXPECT_LT(std::abs(q / q_exact - 1), 0.05);
    EXPECT_LT(largest_speed(sim.particles().fluid), 1e-6);  // the walls' Eq. 9 at float distances
}

// The same contact with an A380-type freezing range (540-595 degC, 389 kJ/kg), linear and as a
// table: the melt by the interface freezes, and the enthalpy of melt and die together stays
// what it was.
TEST(HeatTransfer, EnthalpyOfMeltAndDieIsConservedWhileTheMeltFreezes) {
    const Contact k;
    const Strip s{0.5e-3, 80, 80};
    for (bool table : {false, true}) {
        SolverConfig c = contact_config(s, k, 540, 595, 389e3);
        if (table) c.thermal.melt.liquid_fraction_table = {{540, 0}, {560, 0.1}, {577, 0.5}, {595, 1}};
        Simulation<2> sim = strip_run(c, s);
        run_to(sim, 0.5);
        const ParticleGroup& f = sim.particles().fluid;
        double solid = 0;
        for (std::size_t i = 0; i < f.size(); ++i) solid += f.scalar_data("solid_fraction")[i];
        const double moved = die_heat(sim, s), total = moved + melt_heat(sim, s);
        // What the melt holds above 0 degC, per unit area of an interface: the scale of a float's round-off.
        const double held = k.rho1 * (s.melt * s.dp / 2) * (k.c1 * k.T1 + 389e3);
        std::printf("%s: after 0.5 s %.1f of %zu melt particles' worth solid, heat into the die %.4g J/m^2, total change "
                    "%.3g J/m^2 (%.2g of it, %.2g of the melt's enthalpy)\n",
                    table ? "table" : "linear", solid, f.size(), moved, total, total / moved, total / held);
        EXPECT_GT(solid, 2.0 * s.across);  // at least two columns froze
        EXPECT_LT(std::abs(total), 2e-5 * moved);
        EXPECT_LT(std::abs(total), 1e-6 * held);
    }
}

// --- 3. One-phase Stefan problem ------------------------------------------------------------
// Liquid at its melting point T_m = 0 (a pure metal: solidus = liquidus), the face held at
// T_w = -1 by a die of 1000 times the melt's conductivity and heat capacity; the solid grows
// as s = 2 lambda sqrt(alpha t) with lambda exp(lambda^2) erf(lambda) = St / sqrt(pi),
// St = c_p (T_m - T_w) / L. alpha = 1e-3 m^2/s, melt 0.1 m long at dp = 1.25 mm.
struct StefanFront {
    double lambda_exact = 0, lambda = 0, slope = 0;
};

StefanFront stefan(double stefan_number, double lambda_exact) {
    const Strip s{1.25e-3, 80, 40};
    SolverConfig c = strip_config(s, 1000);
    c.thermal.melt = {1.0, 0.0, 0.0, 1.0 / stefan_number};
    c.thermal.melt_conductivity = 1;
    c.thermal.pour_temperature = 0;
    c.thermal.die_temperature = -1;
    c.thermal.die_density = 1000 * 1000;
    c.thermal.die_specific_heat = 1;
    c.thermal.die_conductivity = 1000;
    Simulation<2> sim = strip_run(c, s);
    const double alpha = 1e-3, L = s.melt * s.dp;
    // Until each front has crossed 0.3 of the melt, in eight steps of time.
    const double t_end = std::pow(0.3 * L / (2 * lambda_exact), 2) / alpha;
    std::vector<double> ts, fronts;
    for (int k = 1; k <= 8; ++k) {
        const double t = t_end * std::pow(2.0, (k - 8) / 2.0);  // 1/11 .. 1 of t_end
        run_to(sim, t);
        const ParticleGroup& f = sim.particles().fluid;
        double solid = 0;  // the solid's thickness on each face: its volume over the two faces' area
        for (std::size_t i = 0; i < f.size(); ++i) solid += f.scalar_data("solid_fraction")[i] * s.dp * s.dp;
        ts.push_back(t);
        fronts.push_back(solid / (2 * s.across * s.dp));
    }
    StefanFront r;
    r.lambda_exact = lambda_exact;
    // lambda from the last three times; the slope of log s against log t over the last five.
    for (int k = 5; k < 8; ++k) r.lambda += fronts[k] / (2 * std::sqrt(alpha * ts[k])) / 3;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 3; k < 8; ++k) {
        const double x = std::log(ts[k]), y = std::log(fronts[k]);
        sx += x; sy += y; sxx += x * x; sxy += x * y;
    }
    r.slope = (5 * sxy - sx * sy) / (5 * sxx - sx * sx);
    std::printf("Stefan St = %.1f: lambda %.4f (exact %.4f, %+.2f %%), front %.1f dp at the end, log-log slope %.3f\n",
                stefan_number, r.lambda, lambda_exact, 100 * (r.lambda / lambda_exact - 1), fronts.back() / s.dp, r.slope);
    return r;
}

TEST(HeatTransfer, StefanFrontGrowsAsTheSquareRootOfTime) {
    for (const auto& [st, lambda] : {std::pair{0.1, 0.2200}, std::pair{0.5, 0.4648}, std::pair{1.0, 0.6201}}) {
        const StefanFront r = stefan(st, lambda);
        EXPECT_LT(std::abs(r.lambda / r.lambda_exact - 1), 0.03) << "St = " << st;
        EXPECT_NEAR(r.slope, 0.5, 0.02) << "St = " << st;
    }
}

// --- 5. A die held at its temperature behind h_c ----------------------------------------------
// A melt layer L = 0.1 m thick between two faces of a die held at T_die, Biot number
// h_c (L/2) / k = 0.01: its mean temperature falls as exp(-2 h_c t / (rho c_p L)) (lumped,
// to 0.3 % at this Biot number).
TEST(HeatTransfer, HeldDieCoolsAThinLayerAtTheInterfaceCoefficient) {
    const Strip s{0.01, 10, 10};
    SolverConfig c = strip_config(s, 1000);
    c.thermal.melt = {1.0, -1e9, -1e9, 0.0};
    c.thermal.melt_conductivity = 1;
    c.thermal.pour_temperature = 1;
    c.thermal.die_temperature = 0;
    c.thermal.heat_transfer_coefficient = 0.2;
    Simulation<2> sim = strip_run(c, s);
    const double L = s.melt * s.dp, tau = 1000 * 1.0 * L / (2 * 0.2);
    run_to(sim, 0.5 * tau);
    const ParticleGroup& f = sim.particles().fluid;
    double mean = 0;
    for (std::size_t i = 0; i < f.size(); ++i) mean += melt_temperature(c.thermal, f.scalar_data("enthalpy")[i]) / f.size();
    const double exact = std::exp(-0.5);
    std::printf("held die, Bi = 0.01: mean temperature %.4f after tau/2 (lumped %.4f), %+.2f %%; %zu steps\n", mean, exact,
                100 * (mean / exact - 1), sim.steps());
    EXPECT_LT(std::abs(mean / exact - 1), 0.03);
}

// --- 5. Fluidity: the flow length of a strip (cases/fluidity_2d.yaml) ----------------------------
// Interface-controlled solidification of a strip of thickness d cooled on both faces: each
// cross-section cools as a lump, rho d / 2 dH/dt = -h_c (T(H) - T_die), so its metal reaches the
// rigidity fraction f_r after
//   t_f = rho d / (2 h_c) integral from H(f_r) to H(T_pour) of dH / (T(H) - T_die)
//       = rho d / (2 h_c) [c_p ln((T_pour - T_die) / (T_l - T_die))
//                          + (c_p + L / (T_l - T_s)) ln((T_l - T_die) / (T_r - T_die))],
// T_r = T_l - f_r (T_l - T_s), and the front, the first metal poured, stops there: L_f = V t_f
// (Flemings 1974, Solidification Processing, Ch. 7, whose closed form takes the mushy zone's
// sensible heat as zero: rho V d (f_r L + c_p (T_pour - T_l)) / (2 h_c (T_l - T_die))).
struct Fluidity {
    double length = 0, front = 0, predicted = 0, flemings = 0, time = 0;
};

Fluidity fluidity(const std::vector<std::string>& sets) {
    const Case c = read_case(std::string(SPHCAST_SOURCE_DIR) + "/cases/fluidity_2d.yaml", sets);
    const ThermalSpec& t = c.thermal;
    const double V = c.inlet.velocity, d = c.inlet.width, T_r = t.liquidus - t.rigid_fraction * (t.liquidus - t.solidus);
    const double integral = t.specific_heat * std::log((t.pour_temperature - t.die_temperature) / (t.liquidus - t.die_temperature)) +
                            (t.specific_heat + t.latent_heat / (t.liquidus - t.solidus)) *
                                std::log((t.liquidus - t.die_temperature) / (T_r - t.die_temperature));
    Fluidity r;
    r.predicted = V * c.density * d / (2 * t.heat_transfer_coefficient) * integral;
    r.flemings = c.density * V * d * (t.rigid_fraction * t.latent_heat + t.specific_heat * (t.pour_temperature - t.liquidus)) /
                 (2 * t.heat_transfer_coefficient * (t.liquidus - t.die_temperature));
    CaseSetup<2> s = build_case_setup<2>(c);
    Simulation<2> sim(solver_config_of(c), std::move(s.particles), s.domain, std::move(s.inlet));
    const ParticleGroup& f = sim.particles().fluid;
    // Run until the first melt reaches f_r and is held: there the strip chokes. (The plug
    // flow's tip is rounded, its first-poured metal pushed off the faces, so the metal just
    // behind the tip freezes first.)
    while (sim.time() < c.end_time && r.length == 0) {
        sim.step(c.end_time);
        const VectorRef<2> x = vector_field<2>(f, "position");
        const float* fs = f.scalar_data("solid_fraction");
        for (std::size_t i = 0; i < f.size(); ++i) {
            r.front = std::max(r.front, double(x.c[0][i]));
            if (fs[i] >= t.rigid_fraction) r.length = std::max(r.length, double(x.c[0][i]));
        }
        r.time = sim.time();
    }
    std::printf("fluidity, k %.0f, pour %.0f degC, die %.0f degC: first melt held at %.1f mm after %.3f s (front at %.1f mm); "
                "V t_f = %.1f mm (%+.1f %%), t_f = %.3f s; Flemings' closed form %.1f mm\n",
                t.conductivity, t.pour_temperature, t.die_temperature, 1e3 * r.length, r.time, 1e3 * r.front, 1e3 * r.predicted,
                100 * (r.length / r.predicted - 1), r.predicted / V, 1e3 * r.flemings);
    return r;
}

// Flemings' estimate is for a strip that cools as a lump, Biot number h_c d / (2 k) << 1: the
// case's melt (k = 95, Bi = 0.1) freezes by the faces some 20 K ahead of its core in the freezing
// range (its own run: the first metal is held 13 % short of V t_f); at k = 475, Bi = 0.02.
TEST(HeatTransfer, FluidityLengthFollowsFlemingsAndThePourAndDieTemperatures) {
    const Fluidity own = fluidity({});
    EXPECT_LT(own.length, own.predicted);
    const std::string lumped = "thermal.melt.conductivity=475";
    const Fluidity base = fluidity({lumped});
    ASSERT_GT(base.length, 0) << "the front did not freeze by time.end";
    EXPECT_LT(std::abs(base.length / base.predicted - 1), 0.1);
    const Fluidity hotter = fluidity({lumped, "thermal.melt.pour_temperature=680"});
    const Fluidity colder = fluidity({lumped, "thermal.die.temperature=100"});
    EXPECT_GT(hotter.length, base.length * 1.05);  // predicted +13 %
    EXPECT_LT(colder.length, base.length * 0.95);  // predicted -21 %
    EXPECT_LT(std::abs(hotter.length / hotter.predicted - 1), 0.1);
    EXPECT_LT(std::abs(colder.length / colder.predicted - 1), 0.1);
}

// The same strip with Morris' viscous term, which reads each melt particle's mushy viscosity
// (LaminarViscosity<true>): measured 81.9 mm, -2.4 %, as with the strain rate to the 0.1 mm
// printed (the heat the strip loses sets the length; the melt is held past f_r either way).
TEST(HeatTransfer, FluidityLengthWithMorrisViscosity) {
    const Fluidity r = fluidity({"thermal.melt.conductivity=475", "numerics.viscous_form=morris"});
    ASSERT_GT(r.length, 0) << "the front did not freeze by time.end";
    EXPECT_LT(std::abs(r.length / r.predicted - 1), 0.1);
}

}  // namespace
}  // namespace sphcast
