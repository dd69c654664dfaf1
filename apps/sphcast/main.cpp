// sphcast command line: arguments -> library calls -> exit code (0 ok, 1 run failed, 2 bad input).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <omp.h>

#include "sphcast/case/reader.hpp"
#include "sphcast/case/schema.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/run/runner.hpp"
#include "sphcast/setup/box_setup.hpp"

namespace {

constexpr const char* usage = R"(sphcast — SPH simulation of mould filling (He, Zhou, Cao, Chen 2011)

usage:
  sphcast run CASE.yaml [--out DIR] [--set KEY=VALUE]... [--threads N] [--overwrite] [--quiet]
  sphcast check CASE.yaml [--set KEY=VALUE]...   validate; print particle counts, dt and memory
  sphcast schema                                  print every case key with its default (markdown)
  sphcast --help | --version

run writes into DIR (default: out/<case name>): case.yaml (the resolved case), series.csv,
summary.json and particles/*.vtu indexed by particles.pvd (open it in ParaView).
An output folder that holds an earlier run is refused unless --overwrite is given.
The case format is documented in docs/case-format.md.
exit codes: 0 success, 1 the run failed, 2 bad input.
)";

struct Args {
    std::string command, case_file, out_dir;
    std::vector<std::string> overrides;
    int threads = 0;
    bool overwrite = false, quiet = false;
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
        } else if (s == "--overwrite") a.overwrite = true;
        else if (s == "--quiet") a.quiet = true;
        else if (s.rfind("--", 0) == 0) throw sphcast::InputError("unknown option " + s + " (see sphcast --help)");
        else if (a.command.empty()) a.command = s;
        else if (a.case_file.empty()) a.case_file = s;
        else throw sphcast::InputError("unexpected argument '" + s + "' (see sphcast --help)");
    }
    return a;
}

template <int D>
void print_check(const sphcast::Case& c) {
    auto s = sphcast::build_box_setup<D>(c);
    const double n = double(s.particles.size());
    const double h = c.h(), g = c.gravity_magnitude();
    const double dt_c = c.cfl_factor * h / c.c0();
    const double dt_f = g > 0 ? c.force_factor * std::sqrt(h / g) : INFINITY;
    const double dt_v = c.viscosity > 0 ? c.viscous_factor * h * h / c.kinematic_viscosity() : INFINITY;
    std::printf("case %s (%dD): %s\n", c.name.c_str(), D, c.source_file.c_str());
    std::printf("particles: %zu (fluid %zu, wall %zu), dp = %g m, h = %g m\n", s.particles.size(),
                s.particles.count(sphcast::Kind::fluid), s.particles.count(sphcast::Kind::wall), c.spacing, h);
    std::printf("c0 = %g m/s, B = %g Pa\n", c.c0(), c.tait_b());
    std::printf("estimated dt = %g s (Courant %g, force %g, viscous %g); about %.0f steps to t_end\n",
                std::min({dt_c, dt_f, dt_v}), dt_c, dt_f, dt_v, (c.end_time - c.start_time) / std::min({dt_c, dt_f, dt_v}));
    std::printf("memory: %.0f bytes per particle, %.1f MiB for the particles\n", double(s.particles.bytes()) / n,
                double(s.particles.bytes()) / 1048576.0);
}

int run(const Args& a) {
    if (a.command == "schema") { std::cout << sphcast::schema_markdown(); return 0; }
    if (a.command != "run" && a.command != "check")
        throw sphcast::InputError(a.command.empty() ? std::string("no command given (see sphcast --help)")
                                                    : "unknown command '" + a.command + "' (see sphcast --help)");
    if (a.case_file.empty()) throw sphcast::InputError("sphcast " + a.command + " needs a case file (see sphcast --help)");
    sphcast::Case c = sphcast::read_case(a.case_file, a.overrides);
    if (a.threads > 0) c.threads = a.threads;
    if (a.command == "check") {
        if (c.dimension == 2) print_check<2>(c); else print_check<3>(c);
        return 0;
    }
    sphcast::RunOptions o;
    o.out_dir = a.out_dir.empty() ? "out/" + c.name : a.out_dir;
    o.overwrite = a.overwrite;
    if (!a.quiet) o.progress = [](const std::string& line) { std::cerr << "sphcast: " << line << "\n"; };
    const sphcast::RunReport r = sphcast::run_case(c, o);
    if (!a.quiet) {
        std::cerr << "sphcast: done in " << r.at("wall_seconds") << " s, " << r.at("steps") << " steps, "
                  << r.at("particle_steps_per_second") << " particle-steps/s; outputs in " << o.out_dir.string() << "\n";
        for (const auto& [k, v] : r.figures) std::cerr << "  " << k << " = " << v << "\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string s = argv[i];
            if (s == "--help" || s == "-h") { std::cout << usage; return 0; }
            if (s == "--version") { std::cout << "sphcast " << SPHCAST_VERSION << "\n"; return 0; }
        }
        return run(parse(argc, argv));
    } catch (const sphcast::InputError& e) {
        std::cerr << "sphcast: error: " << e.what() << "\n";
        return 2;
    } catch (const sphcast::RunError& e) {
        std::cerr << "sphcast: run failed: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "sphcast: run failed: " << e.what() << "\n";
        return 1;
    }
}
