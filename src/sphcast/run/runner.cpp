#include "sphcast/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <optional>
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
#include "sphcast/output/particle_pictures.hpp"
#include "sphcast/output/png.hpp"
#include "sphcast/particles/particle_io.hpp"
#include "sphcast/output/csv_io.hpp"
#include "sphcast/run/checkpoint_file.hpp"
#include "sphcast/run/fill_monitor.hpp"
#include "sphcast/run/run_guard.hpp"
#include "sphcast/run/stop_signal.hpp"
#include "sphcast/setup/case_setup.hpp"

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
        fs::remove_all(dir / "pictures", ec);
    }
    fs::create_directories(dir / "particles", ec);
    fs::create_directories(dir / "pictures", ec);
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
    // resume: continue from o.out_dir's checkpoint instead of starting at the case's start.
    CaseRun(const Case& c, const RunOptions& o, bool resume = false)
        : c_(c), o_(o), resume_(resume), series_(series_columns(c)) {}

    RunReport run() {
        CaseSetup<D> setup = build_case_setup<D>(c_);
        cavity_ = std::move(setup.cavity);
        if (cavity_ && c_.fill.enabled) fill_.emplace(c_, *cavity_);
        RunGuard<D> guard(c_, setup.particles);
        Simulation<D> sim(c_, std::move(setup.particles), setup.domain, std::move(setup.inlet));
        probe_ = make_validation_probe<D>(c_);
        const OutputClock clock(c_);
        const auto t0 = std::chrono::steady_clock::now();
        auto last_note = t0;
        if (resume_) {
            load_checkpoint(sim);
        } else {
            output(sim);
            next_ = clock.next_after(sim.time());
        }
        double& next = next_;
        CheckpointClock checkpoints(o_.checkpoint_every, sim.time());
        std::size_t steps_here = 0;
        while (sim.time() < c_.end_time * (1 - 1e-12)) {
            sim.step(next);
            ++steps_here;
            guard.check(sim);
            particle_steps_ += sim.particles().size();
            if (probe_) probe_->sample(sim.time(), sim.particles());
            if (fill_) fill_->maybe_sample(sim.time(), sim.particles());
            const bool full = fill_ && c_.fill.stop_fraction > 0 && fill_->fill_fraction() >= c_.fill.stop_fraction;
            if (sim.time() >= next * (1 - 1e-12) || full) {
                output(sim);
                next = clock.next_after(sim.time());
            }
            if (full) break;
            const auto now = std::chrono::steady_clock::now();
            if (o_.progress && std::chrono::duration<double>(now - last_note).count() >= o_.progress_seconds) {
                last_note = now;
                o_.progress(status_line(sim, std::chrono::duration<double>(now - t0).count(), steps_here));
            }
            // Checkpoints only from states the guard passed, after the step's outputs.
            const int signal = stop_signal();
            const bool stop = signal != 0 || (o_.stop_after_steps > 0 && steps_here >= o_.stop_after_steps);
            if (o_.write_files && (checkpoints.due(sim.time()) || stop)) save_checkpoint(sim, t0);
            if (stop) return stopped(sim, signal);
        }
        const double wall = wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        RunReport r;
        auto& f = r.figures;
        const auto& p = sim.particles();
        f["steps"] = double(sim.steps());
        f["end_time"] = sim.time();
        f["wall_seconds"] = wall;
        f["particles"] = double(p.size());
        f["fluid_particles"] = double(p.count(Kind::fluid));
        f["wall_particles"] = double(p.count(Kind::wall));
        f["particle_steps_per_second"] = double(particle_steps_) / std::max(wall, 1e-9);
        f["bytes_per_particle"] = double(sim.bytes()) / double(p.size());
        f["peak_memory_bytes"] = double(peak_resident_bytes());
        f["max_density_deviation"] = sim.max_density_deviation();
        f["particles_outside_walls"] = double(particles_outside_walls(c_, p));
        f["threads"] = omp_get_max_threads();
        if (sim.inlet()) add_inlet_figures(sim, f);
        if (fill_) fill_->add_figures(f);
        if (cavity_) f["particles_outside_cavity"] = double(cavity_->fluid_outside(p));
        if (probe_) probe_->finish(sim.time(), p, f);
        if (o_.write_files) {
            if (fill_) fill_->write(o_.out_dir, c_.write_png, c_.picture_width);
            write_sheet();
            write_summary(r);
        }
        return r;
    }

private:
    // A sheet snapshot, kept as particles so a resumed run can draw snapshots.png too.
    struct SheetShot {
        ParticleSet<D> particles;
        std::string title;
    };

    RunReport stopped(const Simulation<D>& sim, int signal) const {
        RunReport r;
        r.stopped_early = true;
        r.stop_signal = signal;
        r.figures["end_time"] = sim.time();
        r.figures["steps"] = double(sim.steps());
        return r;
    }

    // Everything the loop carries from one step to the next, after that step's outputs.
    void save_checkpoint(const Simulation<D>& sim, std::chrono::steady_clock::time_point t0) const {
        BinaryWriter out;
        sim.save(out);
        out.pod(next_);
        out.pod(std::uint64_t(snapshots_));
        out.pod(std::uint64_t(particle_steps_));
        out.pod(wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        save_csv_rows(out, series_);
        out.pod(std::uint64_t(pvd_.entries().size()));
        for (const auto& e : pvd_.entries()) { out.pod(e.time); out.text(e.file); }
        out.pod(std::uint64_t(sheet_.size()));
        for (const SheetShot& shot : sheet_) { save_particles(out, shot.particles); out.text(shot.title); }
        out.pod(std::uint8_t(fill_.has_value()));
        if (fill_) fill_->save(out);
        out.pod(std::uint8_t(probe_ != nullptr));
        if (probe_) probe_->save(out);
        write_checkpoint(checkpoint_path(o_.out_dir), c_, out);
        if (o_.verbose) o_.verbose("checkpoint at t = " + std::to_string(sim.time()) + " s: " + checkpoint_path(o_.out_dir).string());
    }

    void load_checkpoint(Simulation<D>& sim) {
        BinaryReader in = read_checkpoint(checkpoint_path(o_.out_dir), c_);
        sim.load(in);
        next_ = in.pod<double>();
        snapshots_ = std::size_t(in.pod<std::uint64_t>());
        particle_steps_ = std::size_t(in.pod<std::uint64_t>());
        wall_before_ = in.pod<double>();
        load_csv_rows(in, series_);
        const std::uint64_t entries = in.count(sizeof(double) + sizeof(std::uint64_t));
        for (std::uint64_t k = 0; k < entries; ++k) {
            const double t = in.pod<double>();
            pvd_.add(t, in.text());
        }
        const std::uint64_t shots = in.count(1);
        for (std::uint64_t k = 0; k < shots; ++k) {
            ParticleSet<D> p = load_particles<D>(in);
            sheet_.push_back({std::move(p), in.text()});
        }
        const bool had_fill = in.pod<std::uint8_t>() != 0;
        if (had_fill != fill_.has_value()) in.fail("the saved run and this case differ in having a fill monitor");
        if (fill_) fill_->load(in);
        const bool had_probe = in.pod<std::uint8_t>() != 0;
        if (had_probe != (probe_ != nullptr)) in.fail("the saved run and this case differ in having a validation probe");
        if (probe_) probe_->load(in);
        if (!in.at_end()) in.fail("bytes left over after the run's state");
    }

    OrthoView view() const { return ortho_view(c_.view_direction, c_.view_up); }

    static std::vector<std::string> series_columns(const Case& c) {
        std::vector<std::string> cols{"time", "dt", "step", "particles", "fluid_particles", "total_mass",
                                      "kinetic_energy", "potential_energy", "total_energy", "max_density_deviation",
                                      "max_speed"};
        if (c.inlet.active()) for (const char* k : {"injected_mass", "outflow_mass", "fluid_mass_balance"}) cols.push_back(k);
        if (!c.geometry_file.file.empty() && c.fill.enabled) cols.push_back("fill_fraction");
        return cols;
    }

    // Simulated time, fill, step rate, particles and an ETA: from the fill rate when the run
    // stops at a fill fraction, else from the rate of simulated time.
    std::string status_line(const Simulation<D>& sim, double wall, std::size_t steps) const {
        std::ostringstream s;
        s << std::fixed << std::setprecision(2) << "t = " << 1e3 * sim.time() << " ms of " << 1e3 * c_.end_time << " ms";
        double progress = (sim.time() - c_.start_time) / (c_.end_time - c_.start_time);
        if (fill_) {
            s << ", fill " << std::setprecision(1) << 100 * fill_->fill_fraction() << " %";
            if (c_.fill.stop_fraction > 0) progress = std::max(progress, fill_->fill_fraction() / c_.fill.stop_fraction);
        }
        s << std::setprecision(0) << ", " << double(steps) / std::max(wall, 1e-9) << " steps/s, "
          << sim.particles().size() << " particles";
        if (progress > 0.001 && wall > 1) {
            const double left = wall * (1 - progress) / progress;
            s << ", ETA " << int(left / 60) << " min " << int(left) % 60 << " s";
        }
        return s.str();
    }

    // 2D runs hold masses per unit thickness; reports are for the case's thickness.
    double mass_scale() const { return D == 2 ? c_.geometry_file.thickness : 1.0; }

    void add_inlet_figures(const Simulation<D>& sim, std::map<std::string, double>& f) const {
        const double k = mass_scale();
        const Inlet<D>& in = *sim.inlet();
        f["injected_mass"] = k * in.injected_mass();
        f["fluid_mass"] = k * field_stats(sim.particles(), c_.density, gravity_of<D>(c_)).total_mass;
        f["outflow_mass"] = k * sim.outflow_mass();
        f["injected_particles"] = double(in.particles_spawned());
        f["inlet_particles"] = double(sim.particles().count(Kind::inlet_control) + sim.particles().count(Kind::inlet_virtual));
        f["gate_velocity_end"] = in.profile().gate_velocity(sim.time());
        // Volume flow against velocity x gate area: injected volume over the swept gate volume.
        const double swept = in.profile().displacement(c_.start_time, sim.time()) * in.shape().gate_measure;
        f["inlet_flow_ratio"] = swept > 0 ? (in.injected_volume() + in.travel() * in.shape().gate_measure) / swept : 0.0;
    }

    void output(Simulation<D>& sim) {
        const auto& p = sim.particles();
        const FieldStats<D> s = field_stats(p, c_.density, gravity_of<D>(c_));
        const double k = mass_scale();
        std::vector<double> row{sim.time(), sim.last_dt(), double(sim.steps()), double(p.size()), double(s.fluid_count),
                                k * s.total_mass, k * s.kinetic_energy, k * s.potential_energy,
                                k * (s.kinetic_energy + s.potential_energy), sim.density_deviation(), s.max_speed};
        if (sim.inlet()) {
            const double injected = sim.inlet()->injected_mass();
            row.insert(row.end(), {k * injected, k * sim.outflow_mass(), k * (injected - s.total_mass - sim.outflow_mass())});
        }
        double fill = -1;
        if (fill_) {
            fill_->maybe_sample(sim.time(), p, true);
            fill_->record_voids(sim.time());
            fill = fill_->fill_fraction();
            row.push_back(fill);
        }
        series_.add_row(row);
        if (!o_.write_files) return;
        series_.write(o_.out_dir / "series.csv");
        char name[64];
        if (c_.write_png && cavity_) {
            const std::string title = snapshot_title(sim.time(), fill);
            const PlotFrame frame = particle_frame<D>(p, picture_field_of(c_.picture_field), c_.spacing, cavity_->outlines,
                                                      title, view());
            std::snprintf(name, sizeof name, "pictures/frame_%06zu.png", snapshots_);
            PictureOptions o;
            o.width_px = c_.picture_width;
            write_frame_png(o_.out_dir / name, frame, o);
            if (is_sheet_time(sim.time())) sheet_.push_back({p, title});
        }
        if (c_.write_vtu) {
            std::snprintf(name, sizeof name, "particles/particles_%06zu.vtu", snapshots_);
            write_vtu(o_.out_dir / name, p, sim.time());
            pvd_.add(sim.time(), name);
            pvd_.write(o_.out_dir / "particles.pvd");
        }
        if (o_.verbose) o_.verbose("snapshot " + std::to_string(snapshots_) + " at t = " + std::to_string(sim.time()) + " s");
        ++snapshots_;
    }

    const std::vector<double>& sheet_times() const { return c_.sheet_times.empty() ? c_.output_times : c_.sheet_times; }

    bool is_sheet_time(double t) const {
        const auto& times = sheet_times();
        for (std::size_t i = 0; i < times.size() && i < 4; ++i)
            if (std::abs(t - times[i]) <= 1e-9 * std::max(1.0, std::abs(t))) return true;
        return false;
    }

    // The paper's four snapshot times side by side (its Table 1 and Fig. 4).
    void write_sheet() const {
        if (sheet_.empty()) return;
        std::vector<PlotFrame> frames;
        for (const SheetShot& shot : sheet_)
            frames.push_back(particle_frame<D>(shot.particles, picture_field_of(c_.picture_field), c_.spacing,
                                               cavity_->outlines, shot.title, view()));
        PictureOptions o;
        o.width_px = c_.picture_width;
        o.heading = c_.name + ": " + c_.picture_field;
        write_sheet_png(o_.out_dir / "snapshots.png", frames, 2, o);
    }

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
    bool resume_;
    CsvTable series_;
    std::optional<Cavity<D>> cavity_;
    std::optional<FillMonitor<D>> fill_;
    std::unique_ptr<ValidationProbe<D>> probe_;  // validation.type, if any
    std::vector<SheetShot> sheet_;
    PvdIndex pvd_;
    std::size_t snapshots_ = 0;
    double next_ = 0;               // the next output time
    std::size_t particle_steps_ = 0;
    double wall_before_ = 0;        // wall-clock seconds of the run before its last resume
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

RunReport resume_case(const fs::path& dir, RunOptions o, int threads) {
    const fs::path case_file = dir / "case.yaml";
    if (!fs::exists(case_file)) throw InputError(dir.string() + " holds no case.yaml; is it the folder of a run?");
    Case c = read_case(case_file.string());
    if (threads > 0) c.threads = threads;
    o.out_dir = dir;
    o.write_files = true;
    if (c.threads > 0) omp_set_num_threads(c.threads);
    if (c.dimension == 2) return CaseRun<2>(c, o, true).run();
    return CaseRun<3>(c, o, true).run();
}

}  // namespace sphcast
