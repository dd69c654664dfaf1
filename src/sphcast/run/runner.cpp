#include "sphcast/run/runner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <limits>
#include <sstream>

#include <omp.h>

#include "sphcast/analysis/pressure_probe.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/core/archive.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/atomic_file.hpp"
#include "sphcast/run/checkpoint_file.hpp"
#include "sphcast/run/fill_monitor.hpp"
#include "sphcast/run/processes.hpp"
#include "sphcast/run/run_guard.hpp"
#include "sphcast/run/run_outputs.hpp"
#include "sphcast/run/run_summary.hpp"
#include "sphcast/run/status_line.hpp"
#include "sphcast/run/stop_signal.hpp"
#include "sphcast/run/validation_probe.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/solver_config.hpp"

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
class CaseRun {
public:
    // resume: continue from o.out_dir's checkpoint instead of starting at the case's start.
    // The validation probe checks its inputs (its data, whether the run reaches them) here,
    // before a run's folder is made.
    CaseRun(const Case& c, const RunOptions& o, bool resume = false)
        : c_(c), o_(o), resume_(resume), probe_(make_validation_probe<D>(c)) {}

    RunReport run() {
        std::unique_ptr<Distribution<D>> distribution = make_distribution<D>(c_);
        CaseSetup<D> setup = set_up_case<D>(c_, distribution.get(), !resume_);
        cavity_ = std::move(setup.cavity);
        if (cavity_ && c_.fill.enabled)
            fill_.emplace(c_, *cavity_, setup.inlet ? std::optional(setup.inlet->shape().centre) : std::nullopt);
        guard_.emplace(c_, setup.particles, distribution.get());
        Models<D> models;
        if (!c_.probes.empty()) {
            std::vector<Vec<D>> points;
            for (const ProbeSpec& probe : c_.probes) {
                Vec<D> x;
                for (int a = 0; a < D; ++a) x[a] = real(probe.at[a]);
                points.push_back(x);
            }
            probes_ = std::make_shared<PressureProbes<D>>(std::move(points), real(c_.h()));
            models.push_back(probes_);
        }
        Simulation<D> sim(solver_config_of(c_), std::move(setup.particles), setup.domain, std::move(setup.inlet), models,
                          std::move(distribution));
        dist_ = sim.distribution();
        RunOutputs<D> outputs(c_, o_.out_dir, o_.write_files && is_root_process(), cavity_);
        if (dist_ && o_.write_files && c_.vtu_pieces) outputs.write_in_pieces(process_rank(), process_count());
        State state{sim, outputs, *this};
        const OutputClock clock(c_);
        const auto t0 = std::chrono::steady_clock::now();
        auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
        auto last_note = t0;
        if (resume_) {
            load_checkpoint(state);
        } else {
            write_outputs(sim, outputs);
            next_output_ = clock.next_after(sim.time());
        }
        CheckpointClock checkpoints(o_.checkpoint_every, sim.time());
        std::size_t steps_here = 0;
        while (sim.time() < c_.end_time * (1 - 1e-12)) {
            const auto step_start = std::chrono::steady_clock::now();
            sim.step(next_output_);
            stepping_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
            ++steps_here;
            check(*guard_, sim);
            particle_steps_ += dist_ ? dist_->sum(double(dist_->owned(sim.particles()))) : double(sim.particles().size());
            if (probe_) probe_->sample(sim.time(), sim.particles(), AcrossProcesses<D>(dist_));
            if (fill_ && all_agree(fill_->due(sim.time()))) sample_fill(sim, false);
            const bool full = all_agree(fill_ && c_.fill.stop_fraction > 0 && fill_->fill_fraction() >= c_.fill.stop_fraction);
            if (sim.time() >= next_output_ * (1 - 1e-12) || full) {
                write_outputs(sim, outputs);
                next_output_ = clock.next_after(sim.time());
            }
            if (full) break;
            const auto now = std::chrono::steady_clock::now();
            if (o_.progress && is_root_process() && std::chrono::duration<double>(now - last_note).count() >= o_.progress_seconds) {
                last_note = now;
                o_.progress(status_line(c_, sim.time(), fill_ ? fill_->fill_fraction() : -1.0, seconds(), steps_here,
                                        sim.particles().size()));
            }
            // Checkpoints only from states the guard passed, after the step's outputs.
            const int signal = dist_ ? int(dist_->max(stop_signal())) : stop_signal();
            const bool stop = signal != 0 || (o_.stop_after_steps > 0 && steps_here >= o_.stop_after_steps);
            if (o_.write_files && (checkpoints.due(sim.time()) || stop)) {
                wall_seconds_ = wall_before_ + seconds();
                save_checkpoint(sim, outputs);
            }
            if (stop) return stopped(sim, signal);
        }
        // The slowest process's steps: the others wait for it at the next reduction outside them.
        const RunClock timing{wall_before_ + seconds(), particle_steps_, dist_ ? dist_->max(stepping_seconds_) : stepping_seconds_};
        RunReport r;
        const RunTotals totals = totals_of(sim);
        const auto balance = dist_ ? dist_->figures(sim.particles(), timing.wall_seconds) : decltype(dist_->figures(sim.particles(), 0)){};
        r.figures = run_figures<D>(c_, sim, totals, timing, cavity_, fill_ ? &*fill_ : nullptr, probe_.get(), AcrossProcesses<D>(dist_));
        if (!is_root_process()) return RunReport{};
        if (c_.validation.type == "stagnation") add_stagnation_figures(r.figures);
        for (const auto& [key, value] : balance) r.figures[key] = value;
        if (o_.write_files) {
            if (fill_) fill_->write(o_.out_dir, c_.write_png, c_.picture_width);
            write_probes();
            outputs.write_sheet();
            write_summary(o_.out_dir / "summary.json", c_, r.figures);
        }
        return r;
    }

private:
    // Everything the loop carries from one step to the next, after that step's outputs, in
    // the order a checkpoint holds it.
    struct State {
        Simulation<D>& sim;
        RunOutputs<D>& outputs;
        CaseRun& run;

        template <class A>
        void archive(A& a) {
            a(sim);
            a(run.next_output_);
            a(outputs);
            a(run.particle_steps_);
            a(run.wall_seconds_);
            a(run.stepping_seconds_);
            a(*run.guard_);
            if constexpr (A::loading) run.wall_before_ = run.wall_seconds_;
            std::uint8_t has_fill = run.fill_.has_value(), has_probe = run.probe_ != nullptr;
            a(has_fill);
            if constexpr (A::loading)
                if (bool(has_fill) != run.fill_.has_value()) a.fail("the saved run and this case differ in having a fill monitor");
            if (run.fill_) a(*run.fill_);
            a(has_probe);
            if constexpr (A::loading)
                if (bool(has_probe) != (run.probe_ != nullptr)) a.fail("the saved run and this case differ in having a validation probe");
            if (run.probe_) run.probe_->archive(a);
            if (run.probes_) a(*run.probes_);
        }
    };

    // Process 0 reads checkpoint.bin and sends the other processes the state without the
    // particles; each process then reads its share of the part files (parts k, k + N, ... on
    // process k of N, so a checkpoint resumes on any number of processes). A checkpoint with
    // the particles in it (a serial run's) process 0 loads whole; each process gets its
    // particles from it at the first step.
    void load_checkpoint(State& state) {
        CheckpointParts where;
        std::string rest;
        if (is_root_process()) {
            BinaryReader in = read_checkpoint(checkpoint_path(o_.out_dir), c_);
            Loader loader(in);
            loader(where);
            loader.particles = where.parts == 0;
            state.archive(loader);
            if (!in.at_end()) in.fail("bytes left over after the run's state");
            if (dist_) {
                BinaryWriter out;
                Saver saver(out);
                saver.particles = false;
                saver.outputs = false;
                saver(where);
                state.archive(saver);
                rest = out.bytes();
            }
        }
        if (dist_) dist_->broadcast(rest, 0);
        if (!is_root_process()) {
            BinaryReader in(std::move(rest), "process 0's checkpoint");
            Loader loader(in);
            loader.particles = false;
            loader.outputs = false;
            loader(where);
            state.archive(loader);
        }
        on_every_process([&] {
            for (std::uint32_t k = std::uint32_t(process_rank()); k < where.parts; k += std::uint32_t(process_count()))
                load_part(state, where, k);
        });
    }

    void load_part(State& state, const CheckpointParts& where, std::uint32_t k) {
        const fs::path path = checkpoint_part_path(o_.out_dir, where.step, k);
        if (!fs::exists(path))
            throw InputError(path.string() + " is missing: the checkpoint at step " + std::to_string(where.step) + " has " +
                             std::to_string(where.parts) + " parts, one from each process that wrote it; restore it "
                             "(all parts and checkpoint.bin belong together) or start the run again");
        BinaryReader in = read_checkpoint(path, c_);
        Loader loader(in);
        CheckpointPart header;
        loader(header);
        if (header.of.step != where.step || header.of.parts != where.parts || header.part != k)
            in.fail("it is not part " + std::to_string(k) + " of the " + std::to_string(where.parts) +
                    "-part checkpoint at step " + std::to_string(where.step));
        state.sim.archive_part(loader);
        if (!in.at_end()) in.fail("bytes left over after the process's particles");
    }

    // A jet on a plate: the first probe's mean and scatter over the steady window against the
    // stagnation pressure rho0 U^2 / 2 of the inlet's velocity at the end.
    void add_stagnation_figures(Figures& f) const {
        const double u = f.at("gate_velocity_end"), expected = 0.5 * c_.density * u * u;
        double sum = 0, sum2 = 0;
        std::size_t n = 0;
        for (const auto& row : probes_->rows()) {
            if (row[0] < c_.validation.steady_from || !std::isfinite(row[1])) continue;
            sum += row[1];
            sum2 += row[1] * row[1];
            ++n;
        }
        const double mean = n ? sum / double(n) : std::nan(""), var = n ? sum2 / double(n) - mean * mean : std::nan("");
        f["stagnation_expected_pressure"] = expected;
        f["stagnation_pressure"] = mean;
        f["stagnation_error"] = mean / expected - 1;
        f["stagnation_noise"] = std::sqrt(std::max(0.0, var)) / expected;
        f["stagnation_samples"] = double(n);
    }

    // probes.csv: the time and each pressure sensor's reading [Pa] at every step; an empty
    // field where no fluid was within reach of the sensor.
    void write_probes() const {
        if (!probes_ || !o_.write_files) return;
        std::vector<std::string> columns{"time"};
        for (std::size_t k = 0; k < c_.probes.size(); ++k)
            columns.push_back(c_.probes[k].name.empty() ? "probe_" + std::to_string(k) : c_.probes[k].name);
        CsvTable table(columns);
        table.write_nan_as_empty();
        for (const auto& row : probes_->rows()) table.add_row(row);
        table.write(o_.out_dir / "probes.csv");
    }

    // A fill sample (collective): each process's fixed-point sums, added exactly on process 0.
    void sample_fill(const Simulation<D>& sim, bool force) {
        if (!dist_) return fill_->maybe_sample(sim.time(), sim.particles(), force);
        std::vector<std::int64_t> sums = fill_->part_sums(sim.particles(), is_root_process());
        dist_->sum_in_place(sums);
        if (is_root_process()) fill_->sample_parts(sim.time(), sums, force);
    }

    // A snapshot's series figures over every process (collective): the exact sums and the
    // counts add up to one process's, bit for bit, without gathering a particle.
    typename RunOutputs<D>::Sums snapshot_sums(const Simulation<D>& sim, const RunOutputs<D>& outputs) const {
        const FieldSums fluid = outputs.fluid_sums(sim.particles());
        if (!dist_) return {fluid, double(sim.particles().size()), sim.outflow_mass()};
        std::vector<std::int64_t> sums = fluid.sums();
        sums.push_back(std::int64_t(dist_->owned(sim.particles())));
        dist_->sum_in_place(sums);
        const double particles = double(sums.back());
        sums.pop_back();
        const std::array<double, 2> most = fluid.maxima();
        std::array<double, 2> least{-most[0], -most[1]};
        dist_->min_in_place(least);
        return {FieldSums::from(sums, {-least[0], -least[1]}), particles, dist_->sum(sim.outflow_mass())};
    }

    // The run's particles and their memory over every process (collective).
    RunTotals totals_of(const Simulation<D>& sim) const {
        const Particles<D>& p = sim.particles();
        if (!dist_) return {double(p.size()), double(p.wall.size()), double(sim.bytes())};
        std::vector<std::int64_t> totals{std::int64_t(dist_->owned(p)), std::int64_t(owned_count(p.wall)), std::int64_t(sim.bytes())};
        dist_->sum_in_place(totals);  // one reduction
        return {double(totals[0]), double(totals[1]), double(totals[2])};
    }

    // A figure summed over the processes, and a decision all of them share.
    double all(double v) const { return dist_ ? dist_->sum(v) : v; }
    bool all_agree(bool on_root) const {
        if (!dist_) return on_root;
        return dist_->max(is_root_process() && on_root ? 1.0 : 0.0) > 0;
    }

    // Runs f on every process; one that throws stops them all, rather than leaving them
    // waiting for it at a later reduction: each throws the error of the first process that
    // failed (bad input or a failed run), so that process 0 reports it.
    template <class F>
    void on_every_process(F&& f) const {
        if (!dist_) return f();
        std::string failure;  // its kind, 'I' for bad input or 'R' for a failed run, then its message
        try {
            f();
        } catch (const InputError& e) {
            failure = std::string("I") + e.what();
        } catch (const std::exception& e) {
            failure = std::string("R") + e.what();
        }
        const double first = dist_->min(failure.empty() ? double(process_count()) : double(process_rank()));
        if (first >= process_count()) return;
        dist_->broadcast(failure, int(first));
        if (failure[0] == 'I') throw InputError(failure.substr(1));
        throw RunError(failure.substr(1));
    }

    // The guard on every process's particles.
    void check(RunGuard<D>& guard, const Simulation<D>& sim) const {
        on_every_process([&] { guard.check(sim); });
    }

    // A snapshot. A distributed run gathers the particles on process 0 only for a picture or
    // a whole .vtu; its series row comes from reductions.
    void write_outputs(Simulation<D>& sim, RunOutputs<D>& outputs) {
        outputs.write_piece(sim);
        if (fill_) sample_fill(sim, true);
        const auto sums = snapshot_sums(sim, outputs);
        const Particles<D>* whole = nullptr;
        if (const auto needed = outputs.particles_needed(); o_.write_files && needed) {
            if (dist_) dist_->gather(sim.particles(), gathered_, *needed);
            whole = dist_ ? &gathered_ : &sim.particles();
        }
        if (!is_root_process()) return;
        outputs.write(sim, sums, whole, fill_ ? &*fill_ : nullptr);
        write_probes();
        if (o_.verbose) o_.verbose("snapshot at t = " + std::to_string(sim.time()) + " s");
    }

    // A serial run's checkpoint holds the whole run. In a distributed one each process writes
    // its particles to a part file, and once every part is written process 0 writes
    // checkpoint.bin, naming them, with the rest of the state: nothing is gathered, and an
    // interrupted checkpoint leaves the previous one whole (its parts go only after).
    void save_checkpoint(Simulation<D>& sim, RunOutputs<D>& outputs) {
        CheckpointParts where{dist_ ? std::uint32_t(process_count()) : 0u, sim.steps()};
        if (dist_)
            on_every_process([&] {
                BinaryWriter out;
                Saver saver(out);
                CheckpointPart header{where, std::uint32_t(process_rank())};
                saver(header);
                sim.archive_part(saver);
                write_checkpoint(checkpoint_part_path(o_.out_dir, where.step, header.part), c_, out);
            });
        if (!is_root_process()) return;
        State state{sim, outputs, *this};
        BinaryWriter out;
        Saver saver(out);
        saver.particles = !dist_;
        saver(where);
        state.archive(saver);
        write_checkpoint(checkpoint_path(o_.out_dir), c_, out);
        remove_stale_checkpoint_parts(o_.out_dir, where);
        if (o_.verbose) o_.verbose("checkpoint at t = " + std::to_string(sim.time()) + " s: " + checkpoint_path(o_.out_dir).string());
    }

    RunReport stopped(const Simulation<D>& sim, int signal) const {
        RunReport r;
        r.stopped_early = true;
        r.stop_signal = signal;
        r.figures["end_time"] = sim.time();
        r.figures["steps"] = double(sim.steps());
        return r;
    }

    const Case& c_;
    const RunOptions& o_;
    bool resume_;
    std::optional<Cavity<D>> cavity_;
    std::optional<FillMonitor<D>> fill_;
    std::optional<RunGuard<D>> guard_;
    std::unique_ptr<ValidationProbe<D>> probe_;  // validation.type, if any
    std::shared_ptr<PressureProbes<D>> probes_;  // output.probes, if any
    const Distribution<D>* dist_ = nullptr;      // on several processes
    Particles<D> gathered_;                       // the snapshots' gathers, which keep their memory
    double next_output_ = 0;
    double particle_steps_ = 0;
    double wall_seconds_ = 0;  // of the run so far, at the last checkpoint
    double stepping_seconds_ = 0;  // of the run so far, inside the time steps (outputs and samples left out)
    double wall_before_ = 0;   // wall-clock seconds of the run before its last resume
};

template <int D>
RunReport start_run(const Case& c, const RunOptions& o) {
    CaseRun<D> run(c, o);
    if (o.write_files) {
        prepare_output_folder(o.out_dir, o.overwrite);
        write_file_atomic(o.out_dir / "case.yaml", case_to_yaml(c));
    }
    if (c.threads > 0) omp_set_num_threads(c.threads);
    return run.run();
}

}  // namespace

RunReport run_case(const Case& c, const RunOptions& o) {
    return c.dimension == 2 ? start_run<2>(c, o) : start_run<3>(c, o);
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
