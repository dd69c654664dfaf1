// Checkpoint and resume: a run stopped and resumed gives bit-identical particles to one that
// was not; damaged or foreign checkpoints (another case, particle groups with other fields)
// are refused; SIGINT stops a run with a checkpoint; the run guard names what went wrong and
// an unstable run exits 1 keeping its checkpoint; the live progress line on a terminal; a
// long inlet run keeps memory flat and mass exact (soak).
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "sphcast/case/reader.hpp"
#include "sphcast/core/archive.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/output/memory.hpp"
#include "sphcast/run/runner.hpp"
#include "sphcast/run/checkpoint_file.hpp"
#include "sphcast/run/run_guard.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/inlet_setup.hpp"
#include "sphcast/setup/solver_config.hpp"
#include "sphcast/solver/simulation.hpp"

#include "../support/kept_fields.hpp"
#include "../support/temp_dir.hpp"

namespace {

using namespace sphcast;
namespace fs = std::filesystem;

// Whether text holds every one of parts; gtest prints the text when it does not.
testing::AssertionResult has_all(const std::string& text, std::initializer_list<std::string> parts) {
    for (const auto& part : parts)
        if (text.find(part) == std::string::npos) return testing::AssertionFailure() << "'" << part << "' not in: " << text;
    return testing::AssertionSuccess();
}

// The inlet channel of test_inlet.cpp at twice its spacing, one thread.
const char* channel_yaml = R"(
dimension: 2
run: {threads: 1}
particles: {spacing: 0.001}
fluid: {max_velocity: 1.5}
gravity: [0, 0]
time: {end: 0.02, output_interval: 0.005}
geometry:
  wall_planes:
    - {axis: y, position: 0, fluid_side: 1, min: [-0.008, 0], max: [0.03, 0]}
    - {axis: y, position: 0.01, fluid_side: -1, min: [-0.008, 0], max: [0.03, 0]}
  outlets:
    - {min: [0.02, -0.01], max: [0.1, 0.02]}
inlet: {shape: segment, centre: [0, 0.005], normal: [1, 0], width: 0.009, velocity: 1.0}
)";

Case channel(const std::vector<std::string>& overrides = {}) { return read_case_text(channel_yaml, "channel.yaml", overrides); }

// The channel's Simulation; `extra` is declared on the fluid group besides the scheme's fields.
Simulation<2> fresh_simulation(const Case& c, const std::optional<FieldSpec>& extra = std::nullopt) {
    sphcast::Setup<2> setup = build_box_setup<2>(c);
    if (extra) setup.particles.fluid.declare(*extra);
    auto inlet = place_inlet<2>(c, inlet_shape_of<2>(c), setup.particles);
    return Simulation<2>(solver_config_of(c), std::move(setup.particles), setup.domain, std::move(inlet));
}

void save(Simulation<2>& sim, BinaryWriter& out) {
    Saver s(out);
    sim.archive(s);
}

void load(Simulation<2>& sim, BinaryReader& in) {
    Loader l(in);
    sim.archive(l);
}

void run_steps(Simulation<2>& sim, int n) {
    for (int k = 0; k < n; ++k) sim.step(1.0);
}

using test::TempDir;

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(Restart, ResumedSimulationIsBitIdentical) {
    const Case c = channel();
    Simulation<2> whole = fresh_simulation(c);
    run_steps(whole, 150);

    TempDir dir;
    const fs::path file = checkpoint_path(dir.path());
    {
        Simulation<2> first = fresh_simulation(c);
        run_steps(first, 60);
        BinaryWriter out;
        save(first, out);
        write_checkpoint(file, c, out);
    }
    Simulation<2> resumed = fresh_simulation(c);
    BinaryReader in = read_checkpoint(file, c);
    load(resumed, in);
    EXPECT_TRUE(in.at_end());
    run_steps(resumed, 90);

    ASSERT_GT(whole.inlet()->particles_spawned(), 0u);
    // The same particles in the same order (the cell sort of the same state), every kept
    // field bit for bit.
    test::expect_kept_fields_identical(whole.particles(), resumed.particles(), test::Pairing::by_index);
    EXPECT_EQ(whole.time(), resumed.time());
    EXPECT_EQ(whole.steps(), resumed.steps());
    EXPECT_EQ(whole.last_dt(), resumed.last_dt());
    EXPECT_EQ(whole.max_density_deviation(), resumed.max_density_deviation());
    EXPECT_EQ(whole.outflow_mass(), resumed.outflow_mass());
    EXPECT_EQ(whole.outflow_particles(), resumed.outflow_particles());
    EXPECT_EQ(whole.inlet()->travel(), resumed.inlet()->travel());
    EXPECT_EQ(whole.inlet()->particles_spawned(), resumed.inlet()->particles_spawned());
    EXPECT_EQ(whole.inlet()->injected_kinetic_energy(), resumed.inlet()->injected_kinetic_energy());
    EXPECT_EQ(whole.inlet()->injected_mass_moment(), resumed.inlet()->injected_mass_moment());
}

TEST(Restart, DamagedOrForeignCheckpointIsRefused) {
    const Case c = channel();
    TempDir dir;
    const fs::path file = checkpoint_path(dir.path());
    Simulation<2> sim = fresh_simulation(c);
    run_steps(sim, 5);
    BinaryWriter out;
    save(sim, out);
    write_checkpoint(file, c, out);
    const std::string good = read_bytes(file);

    auto message = [&](const Case& k, const std::optional<FieldSpec>& extra = std::nullopt) {
        try {
            Simulation<2> s = fresh_simulation(k, extra);
            BinaryReader in = read_checkpoint(file, k);
            load(s, in);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_TRUE(has_all(message(channel({"fluid.max_velocity=2"})), {"another case"}));

    // The same case, but a build whose melt carries one more kept field (a temperature): the
    // checkpoint's field list is not this build's, and the message names both lists.
    const FieldSpec temperature{"temperature", FieldType::f32, 1, FieldRole::state, true, ""};
    auto listed = [](const std::vector<std::string>& names) {
        std::string s = "[";
        for (const auto& n : names) s += (s.size() > 1 ? ", " : "") + n;
        return s + "]";
    };
    const std::vector<std::string> saved = test::kept_field_names(sim.particles().fluid);
    std::vector<std::string> declared = saved;
    declared.push_back("temperature");
    EXPECT_TRUE(has_all(message(c, temperature), {"particle group 'fluid'", "saved with the fields " + listed(saved),
                                                  "declares " + listed(declared)}));
    EXPECT_EQ(message(c), "no error");  // while the scheme's own groups load it

    write_bytes(file, good.substr(0, good.size() / 2));
    EXPECT_TRUE(has_all(message(c), {"truncated or corrupt"}));

    std::string flipped = good;
    flipped[flipped.size() - 100] ^= 0x5a;
    write_bytes(file, flipped);
    EXPECT_TRUE(has_all(message(c), {"truncated or corrupt"}));

    write_bytes(file, "not a checkpoint at all, just text");
    EXPECT_TRUE(has_all(message(c), {"not an sphcast checkpoint"}));

    fs::remove(file);
    EXPECT_TRUE(has_all(message(c), {"cannot read the checkpoint"}));
}

TEST(RunGuard, NamesTheProblemTimeAndFix) {
    const Case c = channel();
    sphcast::Setup<2> setup = build_box_setup<2>(c);
    auto inlet = place_inlet<2>(c, inlet_shape_of<2>(c), setup.particles);
    RunGuard<2> guard(c, setup.particles);
    Simulation<2> sim(solver_config_of(c), std::move(setup.particles), setup.domain, std::move(inlet));
    run_steps(sim, 40);
    EXPECT_NO_THROW(guard.check(sim));
    auto message = [&] {
        try { guard.check(sim); } catch (const RunError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    ParticleGroup& fluid = sim.particles().fluid;
    ASSERT_FALSE(fluid.empty());
    const std::size_t i = 0;
    const std::string particle = "particle " + std::to_string(integer_field<std::uint32_t>(fluid, "id")[i]) + " at (";
    const real rho = fluid.scalar("density")[i];
    fluid.scalar("density")[i] = real(1.8 * c.density);
    EXPECT_TRUE(has_all(message(), {"density deviates 80", "at t = ", particle, "fluid.max_velocity"}));
    fluid.scalar("density")[i] = rho;
    vector_field<2>(fluid, "velocity").c[1][i] = std::numeric_limits<real>::quiet_NaN();
    EXPECT_TRUE(has_all(message(), {"not finite", particle, "cfl_factor"}));
    vector_field<2>(fluid, "velocity").c[1][i] = 0;
    vector_field<2>(fluid, "position").c[1][i] = 5;
    EXPECT_TRUE(has_all(message(), {"left the domain", particle}));
}

// The CLI: shell command's exit status.
int shell(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RestartCli, StoppedAndResumedRunMatchesUninterrupted) {
    TempDir dir;
    const fs::path yaml = dir.path() / "channel.yaml";
    write_bytes(yaml, channel_yaml);
    const std::string bin = SPHCAST_BINARY;
    const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";
    ASSERT_EQ(shell(bin + " run " + yaml.string() + " --quiet --out " + whole.string()), 0);
    ASSERT_EQ(shell(bin + " run " + yaml.string() + " --quiet --stop-after-steps 150 --checkpoint-every 0.001 --out " +
                    parts.string() + " 2> " + (dir.path() / "stop.txt").string()), 0);
    EXPECT_TRUE(has_all(read_bytes(dir.path() / "stop.txt"), {"sphcast resume " + parts.string()}));
    ASSERT_TRUE(fs::exists(parts / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(parts / "summary.json"));
    ASSERT_EQ(shell(bin + " resume " + parts.string() + " --quiet"), 0);
    for (const char* f : {"series.csv", "particles.pvd", "particles/particles_000004.vtu"})
        EXPECT_TRUE(read_bytes(whole / f) == read_bytes(parts / f)) << f << " differs";
    EXPECT_FALSE(read_bytes(whole / "particles/particles_000004.vtu").empty());
    EXPECT_EQ(shell(bin + " resume " + (dir.path() / "nowhere").string() + " --quiet 2>/dev/null"), 2);
}

// A die run stopped between the snapshot sheet's panels: the panels drawn before the stop come
// from the checkpoint's copies of the particles, pressures included (they once came back zero).
TEST(RestartCli, ResumedDieRunDrawsTheSameSnapshotSheet) {
    TempDir dir;
    const std::string bin = SPHCAST_BINARY, c = std::string(SPHCAST_SOURCE_DIR) + "/cases/s_channel_2d.yaml";
    const std::string set = " --quiet --threads 1 --set particles.spacing=0.002 --set time.end=0.05364 --out ";
    const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";
    ASSERT_EQ(shell(bin + " run " + c + set + whole.string()), 0);
    ASSERT_EQ(shell(bin + " run " + c + set + parts.string() + " --stop-after-steps 3500 2> /dev/null"), 0);
    ASSERT_EQ(shell(bin + " resume " + parts.string() + " --quiet"), 0);
    for (const char* f : {"snapshots.png", "series.csv", "fill.vti", "voids.csv"})
        EXPECT_TRUE(read_bytes(whole / f) == read_bytes(parts / f)) << f << " differs";
}

// With heat transfer (a conducting die): the melt's and the die's enthalpy, the sub-cycled
// thermal passes' phase and the thermal map travel in the checkpoint, so the resumed run's
// temperatures, fill temperatures and fronts' meetings are the uninterrupted run's.
TEST(RestartCli, ResumedThermalRunMatchesUninterrupted) {
    TempDir dir;
    const std::string bin = SPHCAST_BINARY, c = std::string(SPHCAST_SOURCE_DIR) + "/cases/s_channel_2d.yaml";
    const std::string set = " --quiet --threads 1 --set particles.spacing=0.002 --set time.end=0.03 --set time.output_times=[]"
                            " --set thermal.enabled=true --set fluid.density=2380 --set output.picture_field=temperature --out ";
    const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";
    ASSERT_EQ(shell(bin + " run " + c + set + whole.string()), 0);
    ASSERT_EQ(shell(bin + " run " + c + set + parts.string() + " --stop-after-steps 1503 2> /dev/null"), 0);
    ASSERT_TRUE(fs::exists(parts / "checkpoint.bin"));
    ASSERT_EQ(shell(bin + " resume " + parts.string() + " --quiet"), 0);
    for (const char* f : {"series.csv", "fill.vti", "cold_shuts.csv", "temperature_at_fill.png", "particles/particles_000006.vtu"})
        EXPECT_TRUE(read_bytes(whole / f) == read_bytes(parts / f)) << f << " differs";
    EXPECT_NE(read_bytes(whole / "particles/particles_000006.vtu").find("temperature"), std::string::npos);
}

TEST(RestartCli, SigintWritesCheckpointAndExits130) {
    TempDir dir;
    const fs::path yaml = dir.path() / "channel.yaml";
    std::string text = channel_yaml;
    text.replace(text.find("end: 0.02"), 9, "end: 5.0");
    write_bytes(yaml, text);
    const fs::path out = dir.path() / "run", err = dir.path() / "stderr.txt";
    const std::string command = std::string("exec ") + SPHCAST_BINARY + " run " + yaml.string() + " --quiet --out " +
                                out.string() + " 2> " + err.string();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Wait for the first output, so the run is stepping when the signal comes.
    for (int k = 0; k < 200 && !fs::exists(out / "series.csv"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(child, SIGINT);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
    EXPECT_TRUE(has_all(read_bytes(err), {"continue with: sphcast resume " + out.string()}));
}

// A validation case stopped and resumed reports the same validation figures as one run
// straight through: the probe's samples travel in the checkpoint.
TEST(RestartCli, ResumedValidationRunReportsTheSameFigures) {
    TempDir dir;
    const std::string run = std::string(SPHCAST_BINARY) + " run " + SPHCAST_SOURCE_DIR +
                            "/cases/hydrostatic_2d.yaml --set particles.spacing=0.01 --set time.end=0.2 --quiet --out ";
    const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";
    ASSERT_EQ(shell(run + whole.string()), 0);
    ASSERT_EQ(shell(run + parts.string() + " --stop-after-steps 400 2> /dev/null"), 0);  // of 580, in the sampled last quarter
    ASSERT_EQ(shell(std::string(SPHCAST_BINARY) + " resume " + parts.string() + " --quiet"), 0);
    auto figures = [](const fs::path& summary) {
        std::istringstream in(read_bytes(summary));
        std::string line, out;
        while (std::getline(in, line))
            if (line.find("\"hydrostatic_") != std::string::npos || line.find("\"steps\"") != std::string::npos) out += line + "\n";
        return out;
    };
    const std::string expected = figures(whole / "summary.json");
    EXPECT_TRUE(has_all(expected, {"hydrostatic_bottom_error", "hydrostatic_samples"}));
    EXPECT_EQ(figures(parts / "summary.json"), expected);
}

// The paper's scheme stripped of its stabilisers (no artificial viscosity, MLS or XSPH) at a
// Courant factor of 1 blows up within a few milliseconds: the run must stop with exit 1, say
// what, when, where and which setting to change, and keep its outputs and the last
// checkpoint, from which a resume fails the same way.
TEST(RunGuardCli, UnstableRunExits1AndKeepsTheLastCheckpoint) {
    TempDir dir;
    const fs::path yaml = dir.path() / "channel.yaml", out = dir.path() / "run", err = dir.path() / "stderr.txt";
    write_bytes(yaml, channel_yaml);
    const std::string unstable = " --set numerics.time_step.cfl_factor=1 --set numerics.time_step.force_factor=1"
                                 " --set numerics.artificial_viscosity.enabled=false --set numerics.mls.enabled=false"
                                 " --set numerics.xsph.epsilon=0";
    ASSERT_EQ(shell(std::string(SPHCAST_BINARY) + " run " + yaml.string() + unstable +
                    " --checkpoint-every 0.002 --quiet --out " + out.string() + " 2> " + err.string()), 1);
    EXPECT_TRUE(has_all(read_bytes(err), {"run failed", "the density deviates", "at t = ", "particle ", " at (",
                                          "numerics.time_step.cfl_factor", "the last checkpoint are kept"}));
    for (const char* f : {"case.yaml", "series.csv", "particles.pvd", "checkpoint.bin"}) EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    const auto rows = read_csv_numbers(out / "series.csv");
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.front()[0], 0.0);
    const std::string checkpoint = read_bytes(out / "checkpoint.bin");
    EXPECT_EQ(shell(std::string(SPHCAST_BINARY) + " resume " + out.string() + " --quiet 2> " + err.string()), 1);
    EXPECT_TRUE(has_all(read_bytes(err), {"the density deviates", "at t = "}));
    EXPECT_TRUE(read_bytes(out / "checkpoint.bin") == checkpoint);  // the failed resume kept it
}

// On a terminal (a pseudo-terminal from script(1)) the status line is redrawn in place with
// carriage return and erase-line: simulated time, step rate, particles, and an ETA after a
// second of wall time. Without a terminal no redraw codes reach the log.
TEST(ProgressCli, LiveLineOnATerminalPlainLinesOtherwise) {
    TempDir dir;
    const fs::path yaml = dir.path() / "channel.yaml", tty = dir.path() / "tty.txt", log = dir.path() / "log.txt";
    write_bytes(yaml, channel_yaml);
    const std::string run = std::string(SPHCAST_BINARY) + " run " + yaml.string() + " --set time.end=0.4 --out ";
    ASSERT_EQ(shell("script -qfec '" + run + (dir.path() / "a").string() + "' /dev/null > " + tty.string()), 0);
    const std::string screen = read_bytes(tty);
    std::size_t redraws = 0;
    for (std::size_t at = screen.find("\r\x1b[K"); at != std::string::npos; at = screen.find("\r\x1b[K", at + 1)) ++redraws;
    EXPECT_GE(redraws, 3u) << screen;
    EXPECT_TRUE(has_all(screen, {"t = ", " ms of 400.00 ms", " steps/s, ", " particles", ", ETA 0 min ", "done in"}));
    ASSERT_EQ(shell(run + (dir.path() / "b").string() + " 2> " + log.string()), 0);
    const std::string plain = read_bytes(log);
    EXPECT_EQ(plain.find('\r'), std::string::npos) << plain;
    EXPECT_EQ(plain.find('\x1b'), std::string::npos) << plain;
    EXPECT_TRUE(has_all(plain, {"done in"}));
}

// Soak: the inlet channel run for 2 s (100 transits of the channel, about 57 000 steps, every
// output file written) reaches a steady state in which the resident memory stays flat and
// injected = inside + outflow holds exactly at every output.
TEST(Soak, LongInletRunKeepsMemoryFlatAndMassExact) {
    TempDir dir;
    const double end = 2.0;
    const Case c = channel({"time.end=" + std::to_string(end), "time.output_interval=0.05"});
    RunOptions o;
    o.out_dir = dir.path() / "soak";
    o.progress_seconds = 0.1;
    std::vector<std::size_t> rss;
    o.progress = [&](const std::string&) { rss.push_back(resident_bytes()); };
    const RunReport r = run_case(c, o);
    EXPECT_NEAR(r.at("end_time"), end, 1e-12);
    EXPECT_GT(r.at("steps"), 40000);
    ASSERT_GE(rss.size(), 20u);
    const std::size_t settled = rss[rss.size() / 4];
    const std::size_t most = *std::max_element(rss.begin() + rss.size() / 4, rss.end());
    EXPECT_LT(double(most) - double(settled), 256.0 * 1024) << "grew from " << settled << " to " << most << " bytes";
    EXPECT_EQ(r.at("injected_mass"), r.at("fluid_mass") + r.at("outflow_mass"));
    EXPECT_GT(r.at("outflow_mass"), 10 * r.at("fluid_mass"));  // many channel volumes went through
    std::vector<std::string> header;
    const auto rows = read_csv_numbers(o.out_dir / "series.csv", &header);
    const auto col = [&](const std::string& name) { return std::size_t(std::find(header.begin(), header.end(), name) - header.begin()); };
    const std::size_t balance = col("fluid_mass_balance"), fluid = col("fluid_particles");
    ASSERT_LT(balance, header.size());
    ASSERT_EQ(rows.size(), 41u);
    for (const auto& row : rows) EXPECT_EQ(row[balance], 0.0) << "t = " << row[0];
    // Steady: the fluid count over the second half stays within 5 % of its mean.
    double mean = 0;
    for (std::size_t k = 21; k < rows.size(); ++k) mean += rows[k][fluid] / 20;
    for (std::size_t k = 21; k < rows.size(); ++k) EXPECT_NEAR(rows[k][fluid], mean, 0.05 * mean) << "t = " << rows[k][0];
}

}  // namespace
