#include "sphcast/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <omp.h>

#include "sphcast/analysis/hydrostatic.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/output/json.hpp"
#include "sphcast/output/memory.hpp"
#include "sphcast/output/pvd.hpp"
#include "sphcast/output/vtu.hpp"
#include "sphcast/run/simulation.hpp"
#include "sphcast/run/validation_probe.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/inlet_setup.hpp"

namespace fs = std::filesystem;

namespace sphcast {

double RunReport::at(const std::string& key) const {
    const auto it = figures.find(key);
    if (it == figures.end()) throw RunError("the run reported no figure '" + key + "'");
    return it->second;
}

void prepare_output_folder(const fs::path& dir, bool overwrite) {
    std::error_code ec;
    if (fs::exists(dir / "summary.json", ec) || fs::exists(dir / "series.csv", ec)) {
        if (!overwrite)
            throw InputError(dir.string() + " holds an earlier run (summary.json/series.csv); "
                             "choose another --out folder or pass --overwrite to replace it");
        fs::remove_all(dir / "particles", ec);
    }
    fs::create_directories(dir / "particles", ec);
    if (ec) throw InputError("cannot create the output folder " + dir.string() + ": " + ec.message());
}

namespace {

// Output times: every output_interval from the start, plus the extra listed times.
class OutputClock {
public:
    explicit OutputClock(const Case& c) : c_(c), extra_(c.output_times) { std::sort(extra_.begin(), extra_.end()); }

    double next_after(double t) const {
        const double eps = 1e-12 * std::max(1.0, std::abs(t));
        double next = c_.start_time + c_.output_interval * (std::floor((t - c_.start_time) / c_.output_interval + 1e-9) + 1);
        for (double e : extra_)
            if (e > t + eps) { next = std::min(next, e); break; }
        return std::min(next, c_.end_time);
    }

private:
    const Case& c_;
    std::vector<double> extra_;
};

template <int D>
Vec<D, double> gravity_of(const Case& c) {
    Vec<D, double> g;
    for (int a = 0; a < D; ++a) g[a] = c.gravity[a];
    return g;
}

template <int D>
class CaseRun {
public:
    CaseRun(const Case& c, const RunOptions& o) : c_(c), o_(o) {}

    RunReport run() {
        Setup<D> setup = build_box_setup<D>(c_);
        std::optional<Inlet<D>> inlet;
        if (c_.inlet.active()) inlet = place_inlet<D>(c_, inlet_shape_of<D>(c_), setup.particles);
        Simulation<D> sim(c_, std::move(setup.particles), setup.domain, std::move(inlet));
        auto probe = make_validation_probe<D>(c_);
        const OutputClock clock(c_);
        const auto t0 = std::chrono::steady_clock::now();
        auto last_note = t0;
        output(sim);
        double next = clock.next_after(sim.time());
        std::size_t particle_steps = 0;
        while (sim.time() < c_.end_time * (1 - 1e-12)) {
            sim.step(next);
            particle_steps += sim.particles().size();
            if (probe) probe->sample(sim.time(), sim.particles());
            if (sim.time() >= next * (1 - 1e-12)) {
                output(sim);
                next = clock.next_after(sim.time());
            }
            const auto now = std::chrono::steady_clock::now();
            if (o_.progress && now - last_note > std::chrono::seconds(5)) {
                last_note = now;
                std::ostringstream s;
                s << "t = " << sim.time() << " s of " << c_.end_time << ", step " << sim.steps()
                  << ", dt = " << sim.last_dt() << " s";
                o_.progress(s.str());
            }
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        RunReport r;
        auto& f = r.figures;
        const auto& p = sim.particles();
        f["steps"] = double(sim.steps());
        f["end_time"] = sim.time();
        f["wall_seconds"] = wall;
        f["particles"] = double(p.size());
        f["fluid_particles"] = double(p.count(Kind::fluid));
        f["wall_particles"] = double(p.count(Kind::wall));
        f["particle_steps_per_second"] = double(particle_steps) / std::max(wall, 1e-9);
        f["bytes_per_particle"] = double(sim.bytes()) / double(p.size());
        f["peak_memory_bytes"] = double(peak_resident_bytes());
        f["max_density_deviation"] = sim.max_density_deviation();
        if (sim.inlet()) {
            const double k = mass_scale();
            f["injected_mass"] = k * sim.inlet()->injected_mass();
            f["fluid_mass"] = k * field_stats(p, c_.density, gravity_of<D>(c_)).total_mass;
            f["outflow_mass"] = k * sim.outflow_mass();
            f["injected_particles"] = double(sim.inlet()->particles_spawned());
            f["inlet_particles"] = double(p.count(Kind::inlet_control) + p.count(Kind::inlet_virtual));
        }
        f["particles_outside_walls"] = double(particles_outside_walls(c_, p));
        f["threads"] = omp_get_max_threads();
        if (probe) probe->finish(sim.time(), p, f);
        if (o_.write_files) write_summary(r);
        return r;
    }

private:
    void output(Simulation<D>& sim) {
        const auto& p = sim.particles();
        const FieldStats<D> s = field_stats(p, c_.density, gravity_of<D>(c_));
        const double k = mass_scale();
        const double injected = sim.inlet() ? sim.inlet()->injected_mass() : 0.0;
        series_.add_row({sim.time(), sim.last_dt(), double(sim.steps()), double(p.size()), double(s.fluid_count),
                         k * s.total_mass, k * s.kinetic_energy, k * s.potential_energy,
                         k * (s.kinetic_energy + s.potential_energy), sim.density_deviation(), s.max_speed,
                         k * injected, k * sim.outflow_mass()});
        if (!o_.write_files) return;
        series_.write(o_.out_dir / "series.csv");
        if (!c_.write_vtu) return;
        char name[64];
        std::snprintf(name, sizeof name, "particles/particles_%06zu.vtu", snapshots_++);
        write_vtu(o_.out_dir / name, p, sim.time());
        pvd_.add(sim.time(), name);
        pvd_.write(o_.out_dir / "particles.pvd");
    }

    // 2D runs hold masses per unit thickness; reports are for the case's thickness.
    double mass_scale() const { return D == 2 ? c_.geometry_file.thickness : 1.0; }

    void write_summary(const RunReport& r) const {
        JsonObject figures;
        for (const auto& [k, v] : r.figures) figures.set(k, v);
        JsonObject summary;
        summary.set("case", c_.name).set("source", c_.source_file).set("dimension", c_.dimension)
               .set("version", std::string(SPHCAST_VERSION)).set("figures", figures);
        summary.write(o_.out_dir / "summary.json");
    }

    const Case& c_;
    const RunOptions& o_;
    CsvTable series_{{"time", "dt", "step", "particles", "fluid_particles", "total_mass", "kinetic_energy",
                      "potential_energy", "total_energy", "max_density_deviation", "max_speed", "injected_mass",
                      "outflow_mass"}};
    PvdIndex pvd_;
    std::size_t snapshots_ = 0;
};

}  // namespace

RunReport run_case(const Case& c, const RunOptions& o) {
    if (o.write_files) {
        prepare_output_folder(o.out_dir, o.overwrite);
        write_file_atomic(o.out_dir / "case.yaml", case_to_yaml(c));
    }
    if (c.threads > 0) omp_set_num_threads(c.threads);
    if (c.dimension == 2) return CaseRun<2>(c, o).run();
    return CaseRun<3>(c, o).run();
}

}  // namespace sphcast
