// Checkpoint and resume: a run stopped and resumed gives bit-identical particles to one that
// was not; damaged or foreign checkpoints are refused; SIGINT stops a run with a checkpoint;
// the run guard names what went wrong.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "sphcast/case/reader.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/run/checkpoint_file.hpp"
#include "sphcast/run/run_guard.hpp"
#include "sphcast/run/simulation.hpp"
#include "sphcast/setup/box_setup.hpp"
#include "sphcast/setup/inlet_setup.hpp"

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

Simulation<2> fresh_simulation(const Case& c) {
    sphcast::Setup<2> setup = build_box_setup<2>(c);
    auto inlet = place_inlet<2>(c, inlet_shape_of<2>(c), setup.particles);
    return Simulation<2>(c, std::move(setup.particles), setup.domain, std::move(inlet));
}

void run_steps(Simulation<2>& sim, int n) {
    for (int k = 0; k < n; ++k) sim.step(1.0);
}

class TempDir {
public:
    TempDir() : path_(fs::temp_directory_path() / ("sphcast_restart_" + std::to_string(::getpid()) + "_" +
                                                   std::to_string(counter_++))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

private:
    static inline int counter_ = 0;
    fs::path path_;
};

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// Every field of a, reordered by id, is bit for bit the same as b's.
void expect_identical(const ParticleSet<2>& a, const ParticleSet<2>& b) {
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.next_id, b.next_id);
    auto order = [](const ParticleSet<2>& p) {
        std::vector<std::size_t> o(p.size());
        std::iota(o.begin(), o.end(), 0);
        std::sort(o.begin(), o.end(), [&](std::size_t i, std::size_t j) { return p.id[i] < p.id[j]; });
        return o;
    };
    const auto oa = order(a), ob = order(b);
    std::vector<std::string> fa, fb;
    auto gather = [](const ParticleSet<2>& p, const std::vector<std::size_t>& o, std::vector<std::string>& out) {
        p.for_each_field([&](const auto& field) {
            std::string bytes;
            for (std::size_t i : o) bytes.append(reinterpret_cast<const char*>(&field[i]), sizeof(field[i]));
            out.push_back(bytes);
        });
    };
    gather(a, oa, fa);
    gather(b, ob, fb);
    for (std::size_t f = 0; f < fa.size(); ++f) EXPECT_TRUE(fa[f] == fb[f]) << "field " << f << " differs";
}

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
        first.save(out);
        write_checkpoint(file, c, out);
    }
    Simulation<2> resumed = fresh_simulation(c);
    BinaryReader in = read_checkpoint(file, c);
    resumed.load(in);
    EXPECT_TRUE(in.at_end());
    run_steps(resumed, 90);

    ASSERT_GT(whole.inlet()->particles_spawned(), 0u);
    expect_identical(whole.particles(), resumed.particles());
    EXPECT_EQ(whole.time(), resumed.time());
    EXPECT_EQ(whole.steps(), resumed.steps());
    EXPECT_EQ(whole.last_dt(), resumed.last_dt());
    EXPECT_EQ(whole.max_density_deviation(), resumed.max_density_deviation());
    EXPECT_EQ(whole.outflow_mass(), resumed.outflow_mass());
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
    sim.save(out);
    write_checkpoint(file, c, out);
    const std::string good = read_bytes(file);

    auto message = [&](const Case& k) {
        try {
            Simulation<2> s = fresh_simulation(k);
            BinaryReader in = read_checkpoint(file, k);
            s.load(in);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_TRUE(has_all(message(channel({"fluid.max_velocity=2"})), {"another case"}));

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
    Simulation<2> sim(c, std::move(setup.particles), setup.domain, std::move(inlet));
    run_steps(sim, 40);
    EXPECT_NO_THROW(guard.check(sim));
    auto message = [&] {
        try { guard.check(sim); } catch (const RunError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    std::size_t i = 0;
    while (!is_fluid(sim.particles().kind[i])) ++i;
    const real rho = sim.particles().density[i];
    sim.particles().density[i] = real(1.8 * c.density);
    EXPECT_TRUE(has_all(message(), {"density deviates 80", "at t = ", "fluid.max_velocity"}));
    sim.particles().density[i] = rho;
    sim.particles().velocity[i][1] = std::numeric_limits<real>::quiet_NaN();
    EXPECT_TRUE(has_all(message(), {"not finite", "cfl_factor"}));
    sim.particles().velocity[i][1] = 0;
    sim.particles().position[i][1] = 5;
    EXPECT_TRUE(has_all(message(), {"left the domain"}));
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

}  // namespace
