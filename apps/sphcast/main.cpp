// sphcast command line: arguments -> library calls -> exit code (0 ok, 1 run failed, 2 bad input,
// 130 / 143 stopped by SIGINT / SIGTERM with a checkpoint to resume from).
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <malloc.h>
#include <omp.h>
#include <unistd.h>

#include "sphcast/case/reader.hpp"
#include "sphcast/case/schema.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/run/fig5_study.hpp"
#include "sphcast/run/processes.hpp"
#include "sphcast/run/runner.hpp"
#include "sphcast/run/stop_signal.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/setup/memory_check.hpp"

namespace {

constexpr const char* usage = R"(sphcast — SPH simulation of mould filling (He, Zhou, Cao, Chen 2011)

usage:
  sphcast run CASE.yaml [--out DIR] [--set KEY=VALUE]... [--threads N] [--overwrite] [--quiet | --verbose]
                       [--checkpoint-every X]
  sphcast resume DIR [--threads N] [--quiet] [--checkpoint-every X]
                                                  continue the run in DIR from DIR/checkpoint.bin
  sphcast check CASE.yaml [--set KEY=VALUE]...   validate; print particle counts, dt and memory
  sphcast study fig5 CASE.yaml [--out DIR] [--set KEY=VALUE]...
                                                  the paper's Fig. 5: four runs with and without
                                                  artificial viscosity and MLS, compared
  sphcast schema                                  print every case key with its default (markdown)
  sphcast --help | --version

run writes into DIR (default: out/<case name>): case.yaml (the resolved case), series.csv,
summary.json and particles/*.vtu indexed by particles.pvd (open it in ParaView); with a die
drawing also pictures/*.png, snapshots.png, fill_time.png, fill.vti and voids.csv, and with heat
transfer (thermal.enabled) temperature_at_fill.png and cold_shuts.csv.
An output folder that holds an earlier run is refused unless --overwrite is given.
--checkpoint-every X writes DIR/checkpoint.bin (under mpirun with a part file a process,
checkpoint.stepS.partK.bin) every X simulated seconds (e.g. 0.01) or every
X of wall-clock time (30s, 10min, 2h). Ctrl-C (SIGINT) or SIGTERM stops a run after its current
step and writes the checkpoint; `sphcast resume DIR` then finishes it exactly as if it had not
stopped. A run that goes unstable (NaN, particles escaping, density or time step collapse)
stops with a message naming the time and the setting to change, keeping its outputs and its
last checkpoint.
Messages go to stderr, results to files: on a terminal a live status line (simulated time,
fill, steps/s, particles, ETA), otherwise a plain line every 5 s; --quiet prints nothing but
errors, --verbose also each snapshot and checkpoint.
The case format is documented in docs/case-format.md.
exit codes: 0 success, 1 the run failed, 2 bad input, 130 stopped by SIGINT, 143 by SIGTERM
(both resumable).
)";

struct Args {
    std::string command, study, case_file, out_dir;
    std::vector<std::string> overrides;
    sphcast::CheckpointEvery checkpoint_every;
    std::size_t stop_after_steps = 0;  // hidden: stop as if interrupted after N steps (tests)
    int threads = 0;
    bool overwrite = false, quiet = false, verbose = false;
};

std::string value_of(int& i, int argc, char** argv) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw sphcast::InputError("option " + flag + " needs a value (see sphcast --help)");
    return argv[++i];
}

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--out") a.out_dir = value_of(i, argc, argv);
        else if (s == "--set") a.overrides.push_back(value_of(i, argc, argv));
        else if (s == "--threads") {
            const std::string v = value_of(i, argc, argv);
            try { a.threads = std::stoi(v); } catch (...) { a.threads = -1; }
            if (a.threads < 1) throw sphcast::InputError("--threads needs a whole number >= 1 (got '" + v + "')");
        } else if (s == "--checkpoint-every") a.checkpoint_every = sphcast::parse_checkpoint_every(value_of(i, argc, argv));
        else if (s == "--stop-after-steps") {
            const std::string v = value_of(i, argc, argv);
            try { a.stop_after_steps = std::stoul(v); } catch (...) { a.stop_after_steps = 0; }
            if (a.stop_after_steps < 1) throw sphcast::InputError("--stop-after-steps needs a whole number >= 1");
        } else if (s == "--overwrite") a.overwrite = true;
        else if (s == "--quiet") a.quiet = true;
        else if (s == "--verbose") a.verbose = true;
        else if (s.rfind("--", 0) == 0) throw sphcast::InputError("unknown option " + s + " (see sphcast --help)");
        else if (a.command.empty()) a.command = s;
        else if (a.command == "study" && a.study.empty()) a.study = s;
        else if (a.case_file.empty()) a.case_file = s;
        else throw sphcast::InputError("unexpected argument '" + s + "' (see sphcast --help)");
    }
    return a;
}

template <int D>
void print_check(const sphcast::Case& c) {
    auto s = sphcast::build_case_setup<D>(c);
    const double h = c.h(), g = c.gravity_magnitude();
    const double dt_c = c.cfl_factor * h / c.c0();
    const double dt_f = g > 0 ? c.force_factor * std::sqrt(h / g) : INFINITY;
    const double dt_v = c.viscosity > 0 ? c.viscous_factor * h * h / c.kinematic_viscosity() : INFINITY;
    std::printf("case %s (%dD): %s\n", c.name.c_str(), D, c.source_file.c_str());
    std::printf("particles: %zu (fluid %zu, wall %zu), dp = %g m, h = %g m\n", s.particles.size(),
                s.particles.fluid.size(), s.particles.wall.size(), c.spacing, h);
    if (s.inlet) {
        const auto& in = *s.inlet;
        std::printf("inlet: %zu particles across a gate of %g %s, %g m/s at the start, %g kg/s of melt\n",
                    in.shape().offsets.size(), in.shape().gate_measure, D == 2 ? "m" : "m^2", in.profile().gate_velocity(c.start_time),
                    in.profile().gate_velocity(c.start_time) * in.shape().gate_measure * c.density * (D == 2 ? c.geometry_file.thickness : 1.0));
    }
    if (s.cavity) {
        const double cells = s.cavity->measure / std::pow(c.spacing, D);
        std::printf("cavity: %g %s, about %.0f fluid particles when full\n", s.cavity->measure, D == 2 ? "m^2" : "m^3", cells);
        if (s.inlet) {
            const double rate = s.inlet->profile().gate_velocity(c.start_time) * s.inlet->shape().gate_measure;
            std::printf("fill time at the starting gate velocity: %g s\n", s.cavity->measure / rate);
        }
    }
    std::printf("c0 = %g m/s, B = %g Pa\n", c.c0(), c.tait_b());
    std::printf("estimated dt = %g s (Courant %g, force %g, viscous %g); about %.0f steps to t_end\n",
                std::min({dt_c, dt_f, dt_v}), dt_c, dt_f, dt_v, (c.end_time - c.start_time) / std::min({dt_c, dt_f, dt_v}));
    // The run's estimate: each group's declared fields plus the neighbour search and the
    // per-step scratch, with the cavity full of melt where the case fills one.
    const sphcast::ParticleBytes per = sphcast::bytes_per_particle(s.particles);
    const double full = s.cavity ? std::max(double(s.particles.fluid.size()), s.cavity->measure / std::pow(c.spacing, D)) : double(s.particles.fluid.size());
    const sphcast::ParticleEstimate estimate{full + double(s.particles.inlet.size()), double(s.particles.wall.size()), per};
    std::printf("memory: about %.1f MiB for %.0f particles%s (%.0f bytes per fluid particle, %.0f per wall particle)\n",
                estimate.bytes() / 1048576.0, estimate.fluid + estimate.wall, s.cavity ? " with the cavity full" : "", per.fluid,
                per.wall);
}

int run_study(const Args& a, const sphcast::Case& c) {
    if (a.study != "fig5") throw sphcast::InputError("unknown study '" + a.study + "'; the one there is: fig5");
    const std::filesystem::path out = a.out_dir.empty() ? "out/" + c.name + "_fig5" : a.out_dir;
    if (std::filesystem::exists(out / "fig5.csv") && !a.overwrite)
        throw sphcast::InputError(out.string() + " holds an earlier study (fig5.csv); choose another --out or pass --overwrite");
    if (c.threads > 0) omp_set_num_threads(c.threads);
    auto progress = [&](const std::string& line) { if (!a.quiet) std::cerr << "sphcast: " << line << "\n"; };
    const sphcast::Fig5Result r = sphcast::run_fig5_study(c, out, 0.002, progress);
    std::cout << sphcast::fig5_table(r) << "outputs: " << (out / "fig5_pressure.png").string() << ", "
              << (out / "fig5.csv").string() << "\n";
    return 0;
}

// Prints how the run ended; a stopped run's exit code is 128 + the signal (0 for the test hook).
int finish_run(const Args& a, const sphcast::RunOptions& o, const sphcast::RunReport& r) {
    if (r.stopped_early) {
        if (!sphcast::is_root_process()) return r.stop_signal != 0 ? 128 + r.stop_signal : 0;
        std::cerr << "sphcast: stopped at t = " << r.at("end_time") << " s (step " << r.at("steps") << "); checkpoint "
                  << (o.out_dir / "checkpoint.bin").string() << " written; continue with: sphcast resume "
                  << o.out_dir.string() << "\n";
        return r.stop_signal != 0 ? 128 + r.stop_signal : 0;
    }
    if (!a.quiet && sphcast::is_root_process()) {  // process 0 holds a distributed run's figures
        if (isatty(STDERR_FILENO)) std::cerr << "\r\033[K";
        std::cerr << "sphcast: done in " << r.at("wall_seconds") << " s, " << r.at("steps") << " steps, "
                  << r.at("particle_steps_per_second") << " particle-steps/s; outputs in " << o.out_dir.string() << "\n";
        for (const auto& [k, v] : r.figures) std::cerr << "  " << k << " = " << v << "\n";
    }
    return 0;
}

sphcast::RunOptions run_options(const Args& a) {
    sphcast::RunOptions o;
    o.overwrite = a.overwrite;
    o.checkpoint_every = a.checkpoint_every;
    o.stop_after_steps = a.stop_after_steps;
    if (a.quiet) return o;
    // On a terminal one live line, redrawn twice a second; in a log a plain line every 5 s.
    if (isatty(STDERR_FILENO)) {
        o.progress_seconds = 0.5;
        o.progress = [](const std::string& line) { std::cerr << "\r\033[Ksphcast: " << line << std::flush; };
    } else {
        o.progress = [](const std::string& line) { std::cerr << "sphcast: " << line << "\n"; };
    }
    const std::string clear = isatty(STDERR_FILENO) ? "\r\033[K" : "";
    if (a.verbose) o.verbose = [clear](const std::string& line) { std::cerr << clear << "sphcast: " << line << "\n"; };
    return o;
}

int run(const Args& a) {
    if (a.command == "schema") { std::cout << sphcast::schema_markdown(); return 0; }
    if (a.command == "resume") {
        if (a.case_file.empty()) throw sphcast::InputError("sphcast resume needs the folder of a run (see sphcast --help)");
        sphcast::RunOptions o = run_options(a);
        o.out_dir = a.case_file;
        sphcast::install_stop_handlers();
        return finish_run(a, o, sphcast::resume_case(o.out_dir, o, a.threads));
    }
    if (a.command != "run" && a.command != "check" && a.command != "study")
        throw sphcast::InputError(a.command.empty() ? std::string("no command given (see sphcast --help)")
                                                    : "unknown command '" + a.command + "' (see sphcast --help)");
    if (a.case_file.empty()) throw sphcast::InputError("sphcast " + a.command + " needs a case file (see sphcast --help)");
    sphcast::Case c = sphcast::read_case(a.case_file, a.overrides);
    if (a.threads > 0) c.threads = a.threads;
    if (a.command == "check") {
        if (c.dimension == 2) print_check<2>(c); else print_check<3>(c);
        return 0;
    }
    if (a.command == "study") return run_study(a, c);
    sphcast::RunOptions o = run_options(a);
    o.out_dir = a.out_dir.empty() ? "out/" + c.name : a.out_dir;
    sphcast::install_stop_handlers();
    return finish_run(a, o, sphcast::run_case(c, o));
}

}  // namespace

int main(int argc, char** argv) {
    // OpenMP threads that wait at the end of a loop spin before they sleep; libgomp's default
    // spin (300 000 rounds) makes two runs sharing the cores 30-60 times slower. A short spin
    // costs a run alone about 2 %. The runtime reads it when it loads, so set it and start
    // again; OMP_WAIT_POLICY or GOMP_SPINCOUNT in the environment take precedence.
    if (!std::getenv("OMP_WAIT_POLICY") && !std::getenv("GOMP_SPINCOUNT")) {
        ::setenv("GOMP_SPINCOUNT", "2000", 0);
        ::execv("/proc/self/exe", argv);  // returns only if it failed: go on with the default
    }
    // Large blocks (particle fields) always from mmap: freed, they leave the resident set, so
    // a run's peak memory is what it holds, not what the allocator kept.
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    // Under mpirun every process runs the same command; process 0 speaks for them.
    sphcast::Processes processes(argc, argv);
    // A stream in a failed state writes nothing (and, unlike a borrowed buffer, outlives main).
    if (!sphcast::is_root_process()) std::cout.setstate(std::ios_base::badbit);
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string s = argv[i];
            if (s == "--help" || s == "-h") { std::cout << usage; return 0; }
            if (s == "--version") { std::cout << "sphcast " << SPHCAST_VERSION << "\n"; return 0; }
        }
        return run(parse(argc, argv));
    } catch (const sphcast::InputError& e) {
        if (sphcast::is_root_process()) std::cerr << "sphcast: error: " << e.what() << "\n";
        sphcast::abort_processes(2);
        return 2;
    } catch (const sphcast::RunError& e) {
        if (sphcast::is_root_process()) std::cerr << "sphcast: run failed: " << e.what() << "\n";
        sphcast::abort_processes(1);
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "sphcast: run failed: " << e.what() << "\n";
        sphcast::abort_processes(1);
        return 1;
    }
}
