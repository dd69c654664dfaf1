#include "sphcast/run/fig5_study.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/analysis/pressure_noise.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/pictures/particle_pictures.hpp"
#include "sphcast/pictures/picture_layout.hpp"
#include "sphcast/pictures/png.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

namespace sphcast {
namespace {

Vec<2, double> gravity_2d(const Case& c) { return Vec<2, double>{{c.gravity[0], c.gravity[1]}}; }

double front_x(const Particles<2>& p) {
    double x = -1e300;
    const float* px = vector_field<2>(p.fluid, "position").c[0];
    for (std::size_t i = 0; i < p.fluid.size(); ++i) x = std::max(x, double(px[i]));
    return x;
}

// Fills the variant's figures from the state at its end time.
void measure(Fig5Variant& v, const Case& c, const Simulation<2>& sim) {
    ParticleGroup fluid = sim.particles().fluid;
    CellGrid<2> grid;
    grid.build(fluid, real(2 * c.h()), Domain<2>{});
    const CubicSplineKernel<2> kernel(real(c.h()));
    const Inlet<2>& in = *sim.inlet();
    const double u = in.profile().gate_velocity(sim.time());
    v.end_time = sim.time();
    v.pressure_noise = pressure_noise_rms<2>(fluid, grid, kernel);
    v.noise_ratio = v.pressure_noise / (0.5 * c.density * u * u);
    const FieldStats<2> s = field_stats<2>(fluid, c.density, gravity_2d(c));
    const double e_in = in.injected_kinetic_energy() - dot(gravity_2d(c), in.injected_mass_moment());
    v.energy_drift = (s.kinetic_energy + s.potential_energy - e_in) / e_in;
    v.max_density_deviation = sim.max_density_deviation();
    v.splashed = splashed_particles<2>(fluid, grid, 1.5 * c.spacing);
    v.fluid_particles = fluid.size();
}

struct VariantRun {
    Fig5Variant figures;
    PlotFrame frame;
    double hit_time = -1;
};

// Runs one variant to t_stop, or (t_stop < 0) to after_hit past the front reaching the far wall.
VariantRun run_variant(Case c, Fig5Variant v, double t_stop, double after_hit,
                       const std::function<void(const std::string&)>& progress) {
    c.artificial_viscosity = v.artificial_viscosity;
    c.mls = v.mls;
    CaseSetup<2> s = build_case_setup<2>(c);
    const Cavity<2> cavity = *s.cavity;
    const double wall_x = cavity.max[0] - 1.5 * c.spacing;
    Simulation<2> sim(solver_config_of(c), std::move(s.particles), s.domain, std::move(s.inlet));
    VariantRun r;
    double stop = t_stop > 0 ? t_stop : c.end_time;
    auto last_note = std::chrono::steady_clock::now();
    try {
        while (sim.time() < stop * (1 - 1e-12)) {
            sim.step(stop);
            if (r.hit_time < 0 && front_x(sim.particles()) >= wall_x) {
                r.hit_time = sim.time();
                if (t_stop < 0) stop = std::min(stop, r.hit_time + after_hit);
            }
            const auto now = std::chrono::steady_clock::now();
            if (progress && now - last_note > std::chrono::seconds(5)) {
                last_note = now;
                progress(v.label + ": t = " + std::to_string(1e3 * sim.time()) + " ms");
            }
        }
    } catch (const RunError&) {
        char text[64];
        std::snprintf(text, sizeof text, "unstable at %.2f ms", 1e3 * sim.time());
        v.status = text;
    }
    if (t_stop < 0 && r.hit_time < 0)
        throw RunError("fig5 study: the front never reached the far wall (x = " + std::to_string(1e3 * cavity.max[0]) +
                       " mm) by time.end = " + std::to_string(c.end_time) + " s; raise time.end");
    measure(v, c, sim);
    r.frame = particle_frame<2>(sim.particles(), PictureField::pressure, c.spacing, cavity.outlines,
                                v.label + "   t = " + std::to_string(1e3 * sim.time()).substr(0, 5) + " ms");
    r.figures = v;
    return r;
}

std::string ranking_verdict(const std::vector<Fig5Variant>& v) {
    const double a = v[0].pressure_noise, b = v[1].pressure_noise, c = v[2].pressure_noise, d = v[3].pressure_noise;
    std::ostringstream s;
    for (const auto& x : v)
        if (x.status != "ok") s << x.label << " became " << x.status << " (measured there, before the hit). ";
    const bool a_worst = a >= b && a >= c && a >= d, d_best = d <= a && d <= b && d <= c;
    s << "paper's ranking (a) noisiest, (d) smoothest: " << (a_worst && d_best ? "holds" : "does not hold fully") << ".";
    if (!a_worst) s << " (a) is not the noisiest.";
    if (!d_best) s << " (d) is not the smoothest.";
    s << " AV alone " << (b < a ? "reduces" : "does not reduce") << " the noise of (a) by " << 100 * (1 - b / a) << " %;"
      << " MLS alone " << (c < a ? "reduces" : "does not reduce") << " it by " << 100 * (1 - c / a) << " %."
      << " Energy: AV only loses " << -100 * v[1].energy_drift << " % of what the inlet brought in, AV with MLS "
      << -100 * v[3].energy_drift << " %"
      << (std::abs(v[3].energy_drift) < std::abs(v[1].energy_drift) ? ": MLS relieves AV's dissipation, as the paper says."
                                                                       : ": MLS does not relieve AV's dissipation here.");
    return s.str();
}

}  // namespace

Fig5Result run_fig5_study(const Case& c, const std::filesystem::path& out_dir, double after_hit,
                          const std::function<void(const std::string&)>& progress) {
    if (c.dimension != 2 || c.geometry_file.file.empty() || c.inlet.shape == "none")
        throw InputError(c.source_file + ": the fig5 study needs a 2D case with a geometry file and an inlet, "
                         "e.g. cases/s_channel_2d.yaml");
    std::vector<Fig5Variant> specs{{"(a) no AV, no MLS", false, false},
                                   {"(b) AV only", true, false},
                                   {"(c) MLS only", false, true},
                                   {"(d) AV and MLS", true, true}};
    Fig5Result result;
    std::vector<VariantRun> runs(4);
    runs[3] = run_variant(c, specs[3], -1, after_hit, progress);  // (d) finds the hit time
    result.hit_time = runs[3].hit_time;
    const double t_stop = runs[3].figures.end_time;
    for (int k = 0; k < 3; ++k) runs[k] = run_variant(c, specs[k], t_stop, after_hit, progress);
    // One colour range for all panels, from the smoothest variant: an unstable one would wash out the rest.
    const ValueRange range = frame_range(runs[3].frame);
    std::vector<PlotFrame> frames;
    CsvTable table({"variant", "artificial_viscosity", "mls", "end_time", "pressure_noise_pa", "noise_over_dynamic_pressure",
                    "energy_drift", "max_density_deviation", "splashed", "fluid_particles", "completed"});
    for (int k = 0; k < 4; ++k) {
        const Fig5Variant& v = runs[k].figures;
        result.variants.push_back(v);
        frames.push_back(runs[k].frame);
        frames.back().vmin = range.min;
        frames.back().vmax = range.max;
        table.add_row({double(k), double(v.artificial_viscosity), double(v.mls), v.end_time, v.pressure_noise, v.noise_ratio,
                       v.energy_drift, v.max_density_deviation, double(v.splashed), double(v.fluid_particles),
                       v.status == "ok" ? 1.0 : 0.0});
    }
    result.verdict = ranking_verdict(result.variants);
    std::filesystem::create_directories(out_dir);
    table.write(out_dir / "fig5.csv");
    PictureOptions o;
    o.width_px = c.picture_width;
    o.heading = "Fig. 5: pressure just after the front hits the far wall";
    write_sheet_png(out_dir / "fig5_pressure.png", frames, 2, o);
    return result;
}

std::string fig5_table(const Fig5Result& r) {
    std::ostringstream s;
    char line[256];
    std::snprintf(line, sizeof line, "front hits the far wall at %.2f ms (variant d)\n", 1e3 * r.hit_time);
    s << line;
    s << "variant              t [ms]  noise [kPa]  noise/(rho u^2/2)  energy drift  max |rho/rho0-1|  splashed  status\n";
    for (const auto& v : r.variants) {
        std::snprintf(line, sizeof line, "%-20s %6.2f  %11.2f  %17.3f  %11.2f%%  %15.2f%%  %8zu  ", v.label.c_str(),
                      1e3 * v.end_time, 1e-3 * v.pressure_noise, v.noise_ratio, 100 * v.energy_drift,
                      100 * v.max_density_deviation, v.splashed);
        s << line << v.status << "\n";
    }
    s << r.verdict << "\n";
    return s.str();
}

}  // namespace sphcast
