// Case reader: resolved values, --set overrides, the YAML round trip, every error message
// (file, line, key and hint), and the docs generated from the schema.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sphcast/case/reader.hpp"
#include "sphcast/case/schema.hpp"
#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

namespace fs = std::filesystem;
using Vec3 = std::array<double, 3>;

const std::string cases_dir = std::string(SPHCAST_SOURCE_DIR) + "/tests/data/cases/";

// Only the required keys; the error tests edit it by line number.
const std::string minimal =
    "dimension: 2\n"            // 1
    "particles:\n"              // 2
    "  spacing: 0.01\n"         // 3
    "fluid:\n"                  // 4
    "  max_velocity: 2.0\n"     // 5
    "time:\n"                   // 6
    "  end: 1.0\n"              // 7
    "  output_interval: 0.1\n"  // 8
    "geometry:\n"               // 9
    "  fluid_boxes:\n"          // 10
    "    - min: [0, 0]\n"       // 11
    "      max: [0.5, 1.0]\n";  // 12

// `minimal` with line `line` (1-based) replaced by `text`, which may hold several lines.
std::string replaced(int line, const std::string& text) {
    std::istringstream in(minimal);
    std::string out, current;
    for (int n = 1; std::getline(in, current); ++n) out += (n == line ? text : current) + "\n";
    return out;
}

std::string removed(int line) {
    std::istringstream in(minimal);
    std::string out, current;
    for (int n = 1; std::getline(in, current); ++n)
        if (n != line) out += current + "\n";
    return out;
}

// `minimal` in 3D.
std::string minimal_3d() {
    std::string text = replaced(1, "dimension: 3");
    text = text.replace(text.find("[0, 0]"), 6, "[0, 0, 0]");
    return text.replace(text.find("[0.5, 1.0]"), 10, "[0.5, 1.0, 0.2]");
}

// `minimal` with its fluid boxes given as `list`.
std::string with_fluid_boxes(const std::string& list) {
    return minimal.substr(0, minimal.find("  fluid_boxes")) + "  fluid_boxes: " + list + "\n";
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The InputError message from reading `text` as "bad.yaml"; any other exception fails the test.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        read_case_text(text, "bad.yaml", overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "read without an InputError:\n" << text;
    return "";
}

TEST(CaseReader, MinimalCaseTakesEveryDefault) {
    const Case c = read_case_text(minimal, "min.yaml");
    EXPECT_EQ(c.source_file, "min.yaml");
    EXPECT_EQ(c.name, "case");
    EXPECT_EQ(c.dimension, 2);
    EXPECT_EQ(c.spacing, 0.01);
    EXPECT_EQ(c.smoothing_ratio, 1.3);
    EXPECT_EQ(c.density, 1000.0);
    EXPECT_EQ(c.viscosity, 1.0e-3);
    EXPECT_EQ(c.max_velocity, 2.0);
    EXPECT_EQ(c.sound_speed, 0.0);
    EXPECT_EQ(c.c0(), 20.0);
    EXPECT_EQ(c.gamma, 7.0);
    EXPECT_EQ(c.gravity, (Vec3{0, -9.81, 0}));
    EXPECT_EQ(c.start_time, 0.0);
    EXPECT_EQ(c.end_time, 1.0);
    EXPECT_EQ(c.output_interval, 0.1);
    EXPECT_TRUE(c.output_times.empty());
    EXPECT_TRUE(c.artificial_viscosity);
    EXPECT_EQ(c.av_alpha, 0.1);
    EXPECT_EQ(c.av_beta, 0.0);
    EXPECT_EQ(c.xsph_epsilon, 0.3);
    EXPECT_TRUE(c.mls);
    EXPECT_EQ(c.mls_interval, 30);
    EXPECT_EQ(c.cfl_factor, 0.4);
    EXPECT_EQ(c.force_factor, 0.25);
    EXPECT_EQ(c.viscous_factor, 0.125);
    EXPECT_EQ(c.max_dt, 1.0);
    EXPECT_EQ(c.wall_slip, WallSlip::no_slip);
    EXPECT_EQ(c.lj_strength, 1.0);
    EXPECT_EQ(c.lj_r0_ratio, 1.0);
    EXPECT_EQ(c.lj_n1, 12);
    EXPECT_EQ(c.lj_n2, 4);
    EXPECT_EQ(c.wall_layers, 0);
    EXPECT_EQ(c.periodic, (std::array<bool, 3>{false, false, false}));
    EXPECT_EQ(c.domain_min, (Vec3{0, 0, 0}));
    EXPECT_EQ(c.domain_max, (Vec3{0, 0, 0}));
    ASSERT_EQ(c.fluid_boxes.size(), 1u);
    EXPECT_EQ(c.fluid_boxes[0].min, (Vec3{0, 0, 0}));
    EXPECT_EQ(c.fluid_boxes[0].max, (Vec3{0.5, 1.0, 0}));
    EXPECT_EQ(c.fluid_boxes[0].velocity, (Vec3{0, 0, 0}));
    EXPECT_TRUE(c.wall_boxes.empty());
    EXPECT_TRUE(c.wall_planes.empty());
    EXPECT_TRUE(c.write_vtu);
    EXPECT_EQ(c.threads, 0);
    EXPECT_EQ(c.validation.type, "none");
    EXPECT_EQ(c.validation.column_width, 0.0);
    EXPECT_EQ(c.validation.column_height, 0.0);
    EXPECT_EQ(c.validation.gap, 0.0);
    EXPECT_EQ(c.validation.data, "");
}

// numerics.scheme: modern changes the defaults of the keys it names, whatever the order of
// the keys; a key the case gives keeps its value, and `paper` leaves every default alone.
TEST(CaseReader, ModernSchemePresetsItsDefaultsAndTheCaseOverridesThem) {
    const Case paper = read_case_text(minimal, "min.yaml", {"numerics.scheme=paper"});
    EXPECT_EQ(paper.density_diffusion, "none");
    EXPECT_EQ(paper.av_alpha, 0.1);
    EXPECT_TRUE(paper.mls);
    const Case modern = read_case_text(minimal, "min.yaml", {"numerics.scheme=modern"});
    EXPECT_EQ(modern.density_diffusion, "fourtakas");
    EXPECT_EQ(modern.density_diffusion_delta, 0.1);
    EXPECT_EQ(modern.av_alpha, 0.02);
    EXPECT_FALSE(modern.mls);
    EXPECT_EQ(paper.kernel, "cubic_spline");
    EXPECT_EQ(paper.smoothing_ratio, 1.3);
    EXPECT_EQ(modern.kernel, "wendland_c2");
    EXPECT_EQ(modern.smoothing_ratio, 2.0);  // in 2D; 1.73 in 3D (below)
    EXPECT_EQ(paper.lj_speed, "max_velocity");
    EXPECT_EQ(modern.lj_speed, "gate");
    EXPECT_EQ(paper.viscous_form, "strain_rate");
    EXPECT_EQ(modern.viscous_form, "strain_rate");
    EXPECT_FALSE(paper.shifting);
    EXPECT_EQ(paper.shifting_coefficient, 2.0);
    EXPECT_TRUE(modern.shifting);
    EXPECT_EQ(modern.shifting_coefficient, 0.5);
    const Case given = read_case_text(minimal + "numerics: {artificial_viscosity: {alpha: 0.2}, scheme: modern}\n", "min.yaml");
    EXPECT_EQ(given.av_alpha, 0.2);
    EXPECT_EQ(given.density_diffusion, "fourtakas");
    const Case modern_3d = read_case_text(minimal_3d(), "3d.yaml", {"numerics.scheme=modern"});
    EXPECT_EQ(modern_3d.smoothing_ratio, 1.73);
    EXPECT_EQ(modern_3d.kernel, "wendland_c2");
    EXPECT_EQ(read_case_text(minimal_3d(), "3d.yaml").smoothing_ratio, 1.3);
}

TEST(CaseReader, ReadsEveryKeyOfAFile) {
    const std::string path = cases_dir + "full_3d.yaml";
    const Case c = read_case(path);
    EXPECT_EQ(c.source_file, path);
    EXPECT_EQ(c.name, "full");
    EXPECT_EQ(c.dimension, 3);
    EXPECT_EQ(c.spacing, 0.005);
    EXPECT_EQ(c.smoothing_ratio, 1.5);
    EXPECT_EQ(c.density, 998.2);
    EXPECT_EQ(c.viscosity, 0.0015);
    EXPECT_EQ(c.max_velocity, 3.5);
    EXPECT_EQ(c.sound_speed, 50.0);
    EXPECT_EQ(c.c0(), 50.0);
    EXPECT_EQ(c.gamma, 7.5);
    EXPECT_EQ(c.gravity, (Vec3{0.5, -1, -9.8}));
    EXPECT_EQ(c.start_time, 0.1);
    EXPECT_EQ(c.end_time, 2.5);
    EXPECT_EQ(c.output_interval, 0.05);
    EXPECT_EQ(c.output_times, (std::vector<double>{0.2, 1.25}));
    EXPECT_EQ(c.viscous_form, "morris");
    EXPECT_FALSE(c.artificial_viscosity);
    EXPECT_EQ(c.av_alpha, 0.08);
    EXPECT_EQ(c.av_beta, 0.5);
    EXPECT_EQ(c.xsph_epsilon, 0.5);
    EXPECT_FALSE(c.mls);
    EXPECT_EQ(c.mls_interval, 15);
    EXPECT_EQ(c.cfl_factor, 0.3);
    EXPECT_EQ(c.force_factor, 0.2);
    EXPECT_EQ(c.viscous_factor, 0.1);
    EXPECT_EQ(c.max_dt, 0.001);
    EXPECT_EQ(c.wall_slip, WallSlip::free_slip);
    EXPECT_EQ(c.lj_strength, 2.5);
    EXPECT_EQ(c.lj_speed, "gate");
    EXPECT_EQ(c.lj_r0_ratio, 0.9);
    EXPECT_EQ(c.lj_n1, 6);
    EXPECT_EQ(c.lj_n2, 3);
    EXPECT_EQ(c.wall_layers, 3);
    EXPECT_EQ(c.periodic, (std::array<bool, 3>{true, false, true}));
    EXPECT_EQ(c.domain_min, (Vec3{-0.1, 0, -0.2}));
    EXPECT_EQ(c.domain_max, (Vec3{1.1, 0.8, 0.2}));
    ASSERT_EQ(c.fluid_boxes.size(), 2u);
    EXPECT_EQ(c.fluid_boxes[0].min, (Vec3{0, 0, -0.2}));
    EXPECT_EQ(c.fluid_boxes[0].max, (Vec3{0.3, 0.6, 0.2}));
    EXPECT_EQ(c.fluid_boxes[0].velocity, (Vec3{0.1, 0, -0.05}));
    EXPECT_EQ(c.fluid_boxes[1].min, (Vec3{0.5, 0, -0.2}));
    EXPECT_EQ(c.fluid_boxes[1].max, (Vec3{0.6, 0.1, 0.2}));
    EXPECT_EQ(c.fluid_boxes[1].velocity, (Vec3{0, 0, 0}));
    ASSERT_EQ(c.wall_boxes.size(), 1u);
    EXPECT_EQ(c.wall_boxes[0].min, (Vec3{-0.1, 0, -0.2}));
    EXPECT_EQ(c.wall_boxes[0].max, (Vec3{1.1, 0.8, 0.2}));
    EXPECT_EQ(c.wall_boxes[0].open, (std::vector<std::string>{"+y", "-x", "+x", "-z", "+z"}));
    ASSERT_EQ(c.wall_planes.size(), 1u);
    EXPECT_EQ(c.wall_planes[0].axis, 2);
    EXPECT_EQ(c.wall_planes[0].position, 0.05);
    EXPECT_EQ(c.wall_planes[0].fluid_side, -1);
    EXPECT_EQ(c.wall_planes[0].min, (Vec3{0.7, 0, 0}));
    EXPECT_EQ(c.wall_planes[0].max, (Vec3{0.9, 0.1, 0}));
    EXPECT_FALSE(c.write_vtu);
    EXPECT_EQ(c.threads, 4);
    EXPECT_TRUE(c.thermal.enabled);
    EXPECT_EQ(c.thermal.liquidus, 615.0);
    EXPECT_EQ(c.thermal.solidus, 577.0);
    EXPECT_EQ(c.thermal.latent_heat, 4.2e5);
    EXPECT_EQ(c.thermal.specific_heat, 1100.0);
    EXPECT_EQ(c.thermal.conductivity, 80.0);
    EXPECT_EQ(c.thermal.pour_temperature, 700.0);
    EXPECT_EQ(c.thermal.die_temperature, 250.0);
    EXPECT_EQ(c.thermal.die_density, 7700.0);
    EXPECT_EQ(c.thermal.die_specific_heat, 470.0);
    EXPECT_EQ(c.thermal.die_conductivity, 25.0);
    EXPECT_EQ(c.thermal.heat_transfer_coefficient, 0.0);
    EXPECT_EQ(c.validation.type, "dam_break");
    EXPECT_EQ(c.validation.column_width, 0.3);
    EXPECT_EQ(c.validation.column_height, 0.6);
    EXPECT_EQ(c.validation.gap, 0.01);
    // Relative to the case file's folder, not to the current directory.
    EXPECT_EQ(c.validation.data,
              fs::absolute(cases_dir + "dam_front.csv").lexically_normal().string());
}

TEST(CaseReader, VectorDefaultsFollowTheDimension) {
    const Case c = read_case_text(minimal_3d(), "3d.yaml");
    EXPECT_EQ(c.gravity, (Vec3{0, 0, -9.81}));
    EXPECT_EQ(c.fluid_boxes[0].velocity, (Vec3{0, 0, 0}));
    EXPECT_EQ(c.fluid_boxes[0].max, (Vec3{0.5, 1.0, 0.2}));
}

TEST(CaseReader, RoundTripsThroughYaml) {
    const Case minimal_case = read_case_text(minimal, "min.yaml");
    for (const Case& c : {minimal_case, read_case(cases_dir + "full_3d.yaml")}) {
        SCOPED_TRACE(c.source_file);
        const std::string yaml = case_to_yaml(c);
        EXPECT_EQ(read_case_text(yaml, c.source_file), c) << yaml;
    }
}

TEST(CaseReader, RoundTripKeepsEveryBitAndAwkwardText) {
    Case c = read_case_text(minimal, "min.yaml");
    c.name = "tank: #1, \"quoted\"";
    c.spacing = 1.0 / 3.0;
    c.gravity = {0.1 + 0.2, -9.80665, 0};
    c.output_times = {1.0 / 7.0, 1e-300};
    c.fluid_boxes[0].velocity = {-1e-17, 12345678.9, 0};
    EXPECT_EQ(read_case_text(case_to_yaml(c), "min.yaml"), c) << case_to_yaml(c);
}

TEST(CaseReader, OverridesReplaceValuesBeforeValidation) {
    const std::string text = replaced(5, "  max_velocity: 2.0\n  density: -5");
    const Case c = read_case_text(
        text, "o.yaml",
        {"fluid.density=998", "particles.spacing=0.002", "gravity=[0,-9.81]",
         "domain.periodic=[x]", "domain.min=[0, 0]", "domain.max=[2, 1]",
         "walls.slip=free-slip", "name=run 7",
         "geometry.fluid_boxes=[{min: [0, 0], max: [1, 0.5], velocity: [1, 0]}]"});
    EXPECT_EQ(c.density, 998.0);
    EXPECT_EQ(c.spacing, 0.002);
    EXPECT_EQ(c.gravity, (Vec3{0, -9.81, 0}));
    EXPECT_EQ(c.periodic, (std::array<bool, 3>{true, false, false}));
    EXPECT_EQ(c.domain_max, (Vec3{2, 1, 0}));
    EXPECT_EQ(c.wall_slip, WallSlip::free_slip);
    EXPECT_EQ(c.name, "run 7");
    ASSERT_EQ(c.fluid_boxes.size(), 1u);
    EXPECT_EQ(c.fluid_boxes[0].max, (Vec3{1, 0.5, 0}));
    EXPECT_EQ(c.fluid_boxes[0].velocity, (Vec3{1, 0, 0}));
}

TEST(CaseReader, LaterOverrideWins) {
    const Case c = read_case_text(minimal, "o.yaml", {"run.threads=2", "run.threads=3"});
    EXPECT_EQ(c.threads, 3);
}

// A message must point at the place, name the key and say how to fix it.
void expect_message(const std::string& message, const std::string& place, const std::string& key,
                    const std::string& problem, const std::string& fix) {
    EXPECT_NE(message.find(place + ": key '" + key + "': "), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
    EXPECT_NE(message.find(fix), std::string::npos) << message;
}

struct BadInput {
    std::string text;
    std::string place;    // "bad.yaml:LINE:COL"
    std::string key;
    std::string problem;  // what is wrong, with "(got ...)"
    std::string fix;      // part of the hint
};

void expect_errors(const std::vector<BadInput>& cases) {
    for (const auto& bad : cases) {
        SCOPED_TRACE(bad.text);
        expect_message(error_of(bad.text), bad.place, bad.key, bad.problem, bad.fix);
    }
}

const std::string walls_line = "walls:\n  slip: sideways";
const std::string periodic_x =
    "domain:\n  periodic: [x]\n  min: [0, 0]\n  max: [1, 1]";

TEST(CaseReaderErrors, OutOfRange) {
    expect_errors({
        {replaced(3, "  spacing: 0"), "bad.yaml:3:12", "particles.spacing",
         "must be > 0 (got 0)", "Write e.g. 'spacing: 0.01' [m]"},
        {replaced(3, "  spacing: -0.01"), "bad.yaml:3:12", "particles.spacing",
         "must be > 0 (got -0.01)", "spacing: 0.01"},
        {replaced(3, "  spacing: 0.01\n  smoothing_ratio: 0.5"), "bad.yaml:4:20",
         "particles.smoothing_ratio", "must be in [1, 3] (got 0.5)", "smoothing_ratio: 1.3"},
        {replaced(3, "  spacing: 0.01\n  smoothing_ratio: 3.5"), "bad.yaml:4:20",
         "particles.smoothing_ratio", "must be in [1, 3] (got 3.5)", "h/dp"},
        {replaced(5, "  max_velocity: 2.0\n  density: -5"), "bad.yaml:6:12", "fluid.density",
         "must be > 0 (got -5)", "density: 1000"},
        {replaced(5, "  max_velocity: 2.0\n  viscosity: -1e-3"), "bad.yaml:6:14",
         "fluid.viscosity", "must be >= 0 (got -1e-3)", "viscosity: 1.0e-3"},
        {replaced(5, "  max_velocity: 0"), "bad.yaml:5:17", "fluid.max_velocity",
         "must be > 0 (got 0)", "max_velocity: 2.0"},
        {replaced(5, "  max_velocity: .nan"), "bad.yaml:5:17", "fluid.max_velocity",
         "expected a finite number (got .nan)", "max_velocity: 2.0"},
        {replaced(8, "  output_interval: 0"), "bad.yaml:8:20", "time.output_interval",
         "must be > 0 (got 0)", "output_interval: 0.01"},
        {replaced(7, "  end: 0"), "bad.yaml:7:8", "time.end",
         "must be later than time.start (got 0 with time.start 0)", "above time.start"},
        {replaced(7, "  start: 2\n  end: 1"), "bad.yaml:8:8", "time.end",
         "must be later than time.start (got 1 with time.start 2)", "above time.start"},
        {replaced(8, "  output_interval: 0.1\n  output_times: [0.5, 2]"), "bad.yaml:9:23",
         "time.output_times", "within [time.start, time.end] = [0, 1] (got 2)", "Remove it"},
        {replaced(1, "dimension: 4"), "bad.yaml:1:12", "dimension", "must be in [2, 3] (got 4)",
         "dimension: 2"},
        {minimal + "numerics:\n  xsph:\n    epsilon: 1.5", "bad.yaml:15:14",
         "numerics.xsph.epsilon", "must be in [0, 1] (got 1.5)", "epsilon: 0.3"},
        {minimal + "numerics:\n  time_step:\n    cfl_factor: 0", "bad.yaml:15:17",
         "numerics.time_step.cfl_factor", "must be in (0, 1] (got 0)", "cfl_factor: 0.4"},
        {minimal + "numerics:\n  mls:\n    interval: 0", "bad.yaml:15:15",
         "numerics.mls.interval", "must be >= 1 (got 0)", "interval: 30"},
        {minimal + "walls:\n  lj_n1: 4", "bad.yaml:14:10", "walls.lj_n1",
         "walls.lj_n1 must exceed walls.lj_n2 (got 4 and 4)", "'lj_n1: 12'"},
        {minimal + "walls:\n  lj_n2: 0", "bad.yaml:14:10", "walls.lj_n2",
         "must be >= 1 (got 0)", "lj_n2: 4"},
        {minimal + "run:\n  threads: -1", "bad.yaml:14:12", "run.threads",
         "must be >= 0 (got -1)", "threads: 0"},
    });
}

// Issue 15's bad input: each names the key, its line and what to do.
TEST(CaseReaderErrors, ThermalKeys) {
    const std::string on = "thermal:\n  enabled: true\n";
    expect_errors({
        {minimal + "thermal:\n  melt:\n    liquidus: 600", "bad.yaml:15:15", "thermal.melt.liquidus",
         "is given, but thermal.enabled is false, so it would be ignored", "Set 'thermal.enabled: true'"},
        {minimal + on + "  melt:\n    solidus: 620\n    liquidus: 600", "bad.yaml:16:14", "thermal.melt.solidus",
         "is above thermal.melt.liquidus (620 > 600)", "give solidus <= liquidus"},
        {minimal + on + "  melt:\n    conductivity: -95", "bad.yaml:16:19", "thermal.melt.conductivity",
         "must be > 0 (got -95)", "conductivity: 95"},
        {minimal + on + "  melt:\n    latent_heat: -1", "bad.yaml:16:18", "thermal.melt.latent_heat",
         "must be >= 0 (got -1)", "latent_heat: 389e3"},
        {minimal + on + "  die:\n    density: 0", "bad.yaml:16:14", "thermal.die.density", "must be > 0 (got 0)",
         "density: 7800"},
        {minimal + on + "  die:\n    heat_transfer_coefficient: 5000\n    conductivity: 28", "bad.yaml:17:19",
         "thermal.die.conductivity", "is given together with thermal.die.heat_transfer_coefficient",
         "set heat_transfer_coefficient to 0 for a conducting die"},
        {minimal + on + "  melt:\n    fraction_temperatures: [540, 577, 595]\n    liquid_fractions: [0, 1]", "bad.yaml:16:28",
         "thermal.melt.fraction_temperatures", "needs as many entries as thermal.melt.liquid_fractions, at least two (got 3 temperatures and 2 fractions)",
         "liquid_fractions: [0, 0.5, 1]"},
        {minimal + on + "  melt:\n    fraction_temperatures: [540, 530, 595]\n    liquid_fractions: [0, 0.5, 1]", "bad.yaml:16:34",
         "thermal.melt.fraction_temperatures", "must rise (got 530 after 540)", "from the solidus up to the liquidus"},
        {minimal + on + "  melt:\n    fraction_temperatures: [540, 577, 595]\n    liquid_fractions: [0, 0.6, 0.5]", "bad.yaml:17:32",
         "thermal.melt.liquid_fractions", "must not fall as the temperature rises (got 0.5 after 0.6)", "non-decreasing"},
        {minimal + on + "  melt:\n    fraction_temperatures: [540, 595]\n    liquid_fractions: [0.1, 1]", "bad.yaml:17:23",
         "thermal.melt.liquid_fractions", "must run from 0 (at the solidus) to 1 (at the liquidus) (got 0.1 ... 1)", "with 0"},
        {minimal + on + "  melt:\n    solidus: 540\n    fraction_temperatures: [540, 595]\n    liquid_fractions: [0, 1]",
         "bad.yaml:16:14", "thermal.melt.solidus", "is given together with thermal.melt.fraction_temperatures", "Remove it"},
        {minimal + "output:\n  picture_field: temperature", "bad.yaml:14:18", "output.picture_field",
         "'temperature' needs heat transfer, but thermal.enabled is false", "Set 'thermal.enabled: true'"},
    });
    // A held die keeps its temperature key, and a thermal case round-trips without the ignored keys.
    const Case held = read_case_text(minimal + on + "  die:\n    heat_transfer_coefficient: 5000\n    temperature: 180", "ok.yaml");
    EXPECT_EQ(held.thermal.die_temperature, 180.0);
    EXPECT_EQ(read_case_text(case_to_yaml(held), "ok.yaml"), held);
    // A table's ends are the solidus and the liquidus.
    const Case table = read_case_text(minimal + on + "  melt:\n    fraction_temperatures: [540, 577, 600]\n    liquid_fractions: [0, 0.5, 1]",
                                      "ok.yaml");
    EXPECT_EQ(table.thermal.solidus, 540.0);
    EXPECT_EQ(table.thermal.liquidus, 600.0);
    EXPECT_EQ(read_case_text(case_to_yaml(table), "ok.yaml"), table);
}

TEST(CaseReaderErrors, WrongType) {
    expect_errors({
        {replaced(3, "  spacing: small"), "bad.yaml:3:12", "particles.spacing",
         "expected a number (got small)", "spacing: 0.01"},
        {replaced(3, "  spacing:"), "bad.yaml:3:3", "particles.spacing",
         "expected a number (got nothing)", "spacing: 0.01"},
        {replaced(3, "  spacing: [0.01]"), "bad.yaml:3:12", "particles.spacing",
         "expected a number (got [0.01])", "spacing: 0.01"},
        {replaced(1, "dimension: 2.5"), "bad.yaml:1:12", "dimension",
         "expected an integer (got 2.5)", "dimension: 2"},
        {minimal + "numerics:\n  mls:\n    enabled: maybe", "bad.yaml:15:14",
         "numerics.mls.enabled", "expected true or false (got maybe)", "enabled: true"},
        {minimal + "name: [a, b]", "bad.yaml:13:7", "name", "expected a string (got [a, b])",
         "name: case"},
        {minimal + "gravity: 9.81", "bad.yaml:13:10", "gravity",
         "expected a list in brackets (got 9.81)", "gravity: [0, -9.81]"},
        {minimal + "gravity: [0, g]", "bad.yaml:13:14", "gravity", "expected a number (got g)",
         "gravity: [0, -9.81]"},
        {"dimension: 2\nfluid: 5\n", "bad.yaml:2:1", "fluid", "expected a section of keys (got 5)",
         "Indent its keys"},
        {with_fluid_boxes("[1]"), "bad.yaml:10:17", "geometry.fluid_boxes[0]",
         "expected a map of keys (got 1)", "'- {min: [0, 0], max: [0.5, 1]}'"},
    });
}

TEST(CaseReaderErrors, WrongVectorLength) {
    expect_errors({
        {replaced(11, "    - min: [0, 0, 0]"), "bad.yaml:11:12", "geometry.fluid_boxes[0].min",
         "expected 2 numbers, one per axis (dimension is 2) (got [0, 0, 0])", "min: [0, 0]"},
        {minimal + "gravity: [0, 0, -9.81]", "bad.yaml:13:10", "gravity",
         "expected 2 numbers", "gravity: [0, -9.81]"},
        {minimal + "domain:\n  periodic: [x]\n  min: [0]\n  max: [1, 1]", "bad.yaml:15:8",
         "domain.min", "expected 2 numbers", "min: [0, 0]"},
    });
}

TEST(CaseReaderErrors, BoxesNeedMinBelowMax) {
    expect_errors({
        {replaced(12, "      max: [0.5, 0]"), "bad.yaml:11:7", "geometry.fluid_boxes[0].max",
         "must be above min on axis y (got min [0, 0], max [0.5, 0])", "lower corner as min"},
        {replaced(12, "      max: [0.5, 1.0]\n    - min: [1, 1]\n      max: [0, 2]"),
         "bad.yaml:13:7", "geometry.fluid_boxes[1].max", "must be above min on axis x",
         "lower corner as min"},
        {minimal + "  wall_boxes:\n    - min: [0, 0]\n      max: [0, 1]", "bad.yaml:14:7",
         "geometry.wall_boxes[0].max", "must be above min on axis x", "lower corner as min"},
        {minimal + "  wall_planes:\n    - {axis: y, position: 0, fluid_side: 1, min: [1, 0], "
                   "max: [0, 0]}",
         "bad.yaml:14:7", "geometry.wall_planes[0].max", "must be above min on axis x",
         "lower corner as min"},
        {minimal + "domain:\n  periodic: [y]\n  min: [0, 1]\n  max: [1, 1]", "bad.yaml:16:8",
         "domain.max", "must be above domain.min on periodic axis y (got min [0, 1], max [1, 1])",
         "min < max"},
        {with_fluid_boxes("[]"), "bad.yaml:10:16", "geometry.fluid_boxes",
         "needs at least one box when no inlet feeds the run (got [])", "'- {min: [0, 0], max: [0.5, 1]}'"},
    });
}

TEST(CaseReaderErrors, WallPlaneOnItsOwnAxisNeedsNoSpan) {
    const Case c = read_case_text(
        minimal + "  wall_planes:\n    - {axis: y, position: 0, fluid_side: 1, min: [0, 0], "
                  "max: [1, 0]}",
        "planes.yaml");
    ASSERT_EQ(c.wall_planes.size(), 1u);
    EXPECT_EQ(c.wall_planes[0].axis, 1);
    EXPECT_EQ(c.wall_planes[0].fluid_side, 1);
}

TEST(CaseReaderErrors, UnknownChoices) {
    expect_errors({
        {minimal + walls_line, "bad.yaml:14:9", "walls.slip",
         "expected one of 'no-slip', 'free-slip' (got sideways)", "slip: no-slip"},
        {minimal + "domain:\n  periodic: [x, w]\n  min: [0, 0]\n  max: [1, 1]", "bad.yaml:14:17",
         "domain.periodic", "expected one of 'x', 'y' in 2D (got w)", "periodic: [x]"},
        {minimal + "domain:\n  periodic: [z]\n  min: [0, 0]\n  max: [1, 1]", "bad.yaml:14:14",
         "domain.periodic", "expected one of 'x', 'y' in 2D (got z)", "periodic: [x]"},
        {minimal + "  wall_boxes:\n    - min: [0, 0]\n      max: [1, 1]\n      open: [top]",
         "bad.yaml:16:14", "geometry.wall_boxes[0].open",
         "expected one of '-x', '+x', '-y', '+y' in 2D (got top)", "open: [\"+y\"]"},
        {minimal + "  wall_planes:\n    - {axis: q, position: 0, fluid_side: 1, min: [0, 0], "
                   "max: [1, 0]}",
         "bad.yaml:14:14", "geometry.wall_planes[0].axis", "expected one of 'x', 'y' in 2D (got q)",
         "axis: y"},
        {minimal + "  wall_planes:\n    - {axis: y, position: 0, fluid_side: 0, min: [0, 0], "
                   "max: [1, 0]}",
         "bad.yaml:14:42", "geometry.wall_planes[0].fluid_side", "must be 1 or -1 (got 0)",
         "fluid_side: 1"},
        {minimal + "validation:\n  type: dambreak", "bad.yaml:14:9", "validation.type",
         "expected one of 'none', 'hydrostatic', 'dam_break', 'poiseuille', 'stagnation' (got dambreak)",
         "type: none"},
    });
}

TEST(CaseReaderErrors, UnknownKeysSuggestTheNearest) {
    expect_errors({
        {replaced(5, "  max_velocity: 2.0\n  viscosty: 1e-3"), "bad.yaml:6:3",
         "fluid.viscosty", "unknown key", "Did you mean 'fluid.viscosity'?"},
        {replaced(3, "  spacing: 0.01\n  smooth: 1.2"), "bad.yaml:4:3", "particles.smooth",
         "unknown key", "Did you mean 'particles.smoothing_ratio'?"},
        {minimal + "fluids:\n  density: 1000", "bad.yaml:13:1", "fluids", "unknown key",
         "Did you mean 'fluid'?"},
        {minimal + "numerics:\n  xsph:\n    epsilom: 0.2", "bad.yaml:15:5",
         "numerics.xsph.epsilom", "unknown key", "Did you mean 'numerics.xsph.epsilon'?"},
        {replaced(12, "      mx: [0.5, 1.0]"), "bad.yaml:12:7", "geometry.fluid_boxes[0].mx",
         "unknown key", "Did you mean 'max'?"},
        {minimal + "  wall_boxes:\n    - {min: [0, 0], max: [1, 1], opn: []}", "bad.yaml:14:34",
         "geometry.wall_boxes[0].opn", "unknown key", "Did you mean 'open'?"},
        {replaced(3, "  spacing: 0.01\n  spacing: 0.02"), "bad.yaml:4:3", "particles.spacing",
         "given twice", "Keep one"},
    });
}

TEST(CaseReaderErrors, MissingRequiredKeys) {
    expect_errors({
        {removed(1), "bad.yaml:1:1", "dimension", "missing; it is required",
         "Add the line 'dimension: 2' at the top level"},
        {removed(3), "bad.yaml:2:1", "particles.spacing", "missing; it is required",
         "Add the line 'spacing: 0.01' inside 'particles'"},
        {removed(5), "bad.yaml:4:1", "fluid.max_velocity", "missing",
         "Add the line 'max_velocity: 2.0' inside 'fluid'"},
        {removed(7), "bad.yaml:6:1", "time.end", "missing",
         "Add the line 'end: 1.0' inside 'time'"},
        {removed(8), "bad.yaml:6:1", "time.output_interval", "missing",
         "'output_interval: 0.01'"},
        {minimal.substr(0, minimal.find("  fluid_boxes")), "bad.yaml:9:1",
         "geometry.fluid_boxes", "needs at least one box", "'- {min: [0, 0], max: [0.5, 1]}'"},
        {replaced(11, "    - velocity: [0, 0]"), "bad.yaml:11:7", "geometry.fluid_boxes[0].min",
         "missing", "Add the line 'min: [0, 0]' inside 'geometry.fluid_boxes[0]'"},
        {minimal + "domain:\n  periodic: [x]", "bad.yaml:14:13", "domain.min", "missing",
         "Add the line 'min: [0, 0]' inside 'domain'"},
        {minimal + "domain:\n  periodic: [x]\n  min: [0, 0]", "bad.yaml:14:13", "domain.max",
         "missing", "'max: [1, 1]'"},
        {minimal + "  wall_planes:\n    - {axis: y, fluid_side: 1, min: [0, 0], max: [1, 0]}",
         "bad.yaml:14:7", "geometry.wall_planes[0].position", "missing", "'position: 0'"},
    });
}

TEST(CaseReaderErrors, EmptyFileListsTheFirstMissingKey) {
    expect_message(error_of(""), "bad.yaml", "dimension", "missing", "dimension: 2");
}

TEST(CaseReaderErrors, NotAMap) {
    const std::string message = error_of("- dimension: 2\n");
    EXPECT_NE(message.find("bad.yaml:1:1: a case file is a map of keys"), std::string::npos)
        << message;
}

TEST(CaseReaderErrors, DataFileMustExist) {
    const std::string message = error_of(minimal + "validation:\n  data: no_such.csv");
    expect_message(message, "bad.yaml:14:9", "validation.data", "no such file",
                   "relative to the case file");
    EXPECT_NE(message.find((fs::current_path() / "no_such.csv").string()), std::string::npos)
        << message;
}

TEST(CaseReaderErrors, MissingFile) {
    const std::string path = cases_dir + "no_such_case.yaml";
    try {
        read_case(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path + ": cannot read the case file: No such file"),
                  std::string::npos) << message;
        EXPECT_NE(message.find("Check the path"), std::string::npos) << message;
    }
    EXPECT_THROW(read_case(cases_dir), InputError);
}

TEST(CaseReaderErrors, SyntaxErrorGivesLineAndColumn) {
    const std::string path = cases_dir + "syntax_error.yaml";
    try {
        read_case(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path + ":4:6: YAML syntax error: end of sequence flow not found"),
                  std::string::npos) << message;
        EXPECT_NE(message.find("Check the indentation"), std::string::npos) << message;
    }
}

TEST(CaseReaderErrors, BadOverrides) {
    expect_message(error_of(minimal, {"fluid.viscosty=1"}), "--set fluid.viscosty=1",
                   "fluid.viscosty", "unknown key", "Did you mean 'fluid.viscosity'?");
    expect_message(error_of(minimal, {"particles.spacing=-1"}), "--set particles.spacing=-1",
                   "particles.spacing", "must be > 0 (got -1)", "spacing: 0.01");
    expect_message(error_of(minimal, {"domain.periodic=[x]"}), "--set domain.periodic=[x]",
                   "domain.min", "missing", "'min: [0, 0]'");
    expect_message(error_of(minimal, {"fluid=1"}), "--set fluid=1", "fluid",
                   "is a section, not a key", "--set fluid.density=...");
    expect_message(error_of(minimal, {"geometry.fluid_boxes[].min=[0, 0]"}),
                   "--set geometry.fluid_boxes[].min=[0, 0]", "geometry.fluid_boxes[].min",
                   "unknown key", "Did you mean 'geometry.fluid_boxes'?");
    expect_message(error_of(minimal, {"gravity=[0,"}), "--set gravity=[0,", "gravity",
                   "not valid YAML", "Write lists as [a, b]");
    expect_message(error_of(minimal, {"geometry.fluid_boxes=[{min: [0, 0], max: [0, 1]}]"}),
                   "--set geometry.fluid_boxes=[{min: [0, 0], max: [0, 1]}]",
                   "geometry.fluid_boxes[0].max", "must be above min on axis x", "lower corner");
    const std::string message = error_of(minimal, {"particles.spacing"});
    EXPECT_NE(message.find("--set particles.spacing: expected key=value"), std::string::npos)
        << message;
}

TEST(CaseSchema, EveryKeyIsDocumentedAndRequiredKeysHaveAnExample) {
    for (const auto& key : case_keys()) {
        SCOPED_TRACE(std::string(key.path));
        EXPECT_FALSE(key.doc.empty());
        EXPECT_NE(key.field, nullptr);
        EXPECT_EQ(key.required, key.default_yaml.empty());
        EXPECT_FALSE(example_for(key).empty());
        EXPECT_EQ(find_case_key(key.path), &key);  // paths are unique
    }
}

TEST(CaseSchema, DocsHoldTheGeneratedTable) {
    const std::string docs = read_file(std::string(SPHCAST_SOURCE_DIR) + "/docs/case-format.md");
    const std::string table = schema_markdown();
    EXPECT_EQ(std::count(table.begin(), table.end(), '\n'),
              static_cast<std::ptrdiff_t>(case_keys().size() + 2));
    EXPECT_NE(docs.find(table), std::string::npos)
        << "docs/case-format.md is out of date; paste this table into it:\n" << table;
}

TEST(CaseSchema, DocsExampleIsAValidCase) {
    const std::string docs = read_file(std::string(SPHCAST_SOURCE_DIR) + "/docs/case-format.md");
    const auto begin = docs.find("```yaml\n");
    ASSERT_NE(begin, std::string::npos);
    const auto end = docs.find("```\n", begin + 8);
    const Case c = read_case_text(docs.substr(begin + 8, end - begin - 8), "docs/case-format.md");
    EXPECT_EQ(c.name, "dam_break_2d");
    EXPECT_EQ(c.wall_slip, WallSlip::free_slip);
    ASSERT_EQ(c.wall_boxes.size(), 1u);
    EXPECT_EQ(c.wall_boxes[0].open, std::vector<std::string>{"+y"});
    EXPECT_EQ(c.validation.type, "dam_break");
}

}  // namespace
}  // namespace sphcast

namespace sphcast {
namespace {

// `minimal` up to its geometry (lines 1-8), then `tail`.
std::string head_with(const std::string& tail) {
    std::istringstream in(minimal);
    std::string out, line;
    for (int n = 1; n <= 8 && std::getline(in, line); ++n) out += line + "\n";
    return out + tail;
}

const std::string segment = "inlet:\n  shape: segment\n  centre: [0, 0.05]\n  normal: [1, 0]\n  width: 0.05\n";

TEST(CaseReader, AnInletReplacesTheFluidBoxes) {
    const Case c = read_case_text(head_with(segment + "  velocity: 8.7\n"), "in.yaml");
    EXPECT_TRUE(c.fluid_boxes.empty());
    EXPECT_EQ(c.inlet.shape, "segment");
    EXPECT_EQ(c.inlet.velocity, 8.7);
    const Case t = read_case_text(head_with(segment + "  profile:\n    time: [0, 0.1, 0.12]\n    velocity: [0.3, 0.3, 5]\n"
                                                      "  plunger_area: 0.002\n"), "in.yaml");
    EXPECT_EQ(t.inlet.profile_velocity, (std::vector<double>{0.3, 0.3, 5}));
    EXPECT_EQ(t.inlet.plunger_area, 0.002);
}

TEST(CaseReaderErrors, InletAndShotProfile) {
    expect_errors({
        {head_with(""), "bad.yaml:1:1", "geometry.fluid_boxes", "needs at least one box when no inlet feeds the run", "or an inlet"},
        {head_with(segment), "bad.yaml:9:1", "inlet.velocity", "must be above 0 when there is no inlet.profile",
         "Give either a constant 'velocity'"},
        {head_with(segment + "  velocity: .nan\n"), "bad.yaml:14:13", "inlet.velocity", "expected a finite number (got .nan)",
         "velocity: 0"},
        {head_with(segment + "  velocity: -2\n"), "bad.yaml:14:13", "inlet.velocity", "must be >= 0 (got -2)", "velocity: 0"},
        {head_with(segment + "  velocity: 3\n  profile:\n    time: [0]\n    velocity: [1]\n"), "bad.yaml:14:13",
         "inlet.velocity", "is given together with inlet.profile", "either"},
        {head_with(segment + "  profile:\n    time: [0, 0.2, 0.1]\n    velocity: [1, 2, 3]\n"), "bad.yaml:15:20",
         "inlet.profile.time", "must increase (entry 2 is 0.1 after 0.2)", "increasing order"},
        {head_with(segment + "  profile:\n    time: [0, 0.2]\n    velocity: [1]\n"), "bad.yaml:16:15",
         "inlet.profile.velocity", "has 1 entries but inlet.profile.time has 2", "one velocity per time"},
        {head_with(segment + "  profile:\n    time: [0, 0.2]\n    velocity: [0, 0]\n"), "bad.yaml:16:15",
         "inlet.profile.velocity", "is zero throughout", "moves"},
        {head_with("inlet:\n  shape: circle\n  velocity: 9\n"), "bad.yaml:10:10", "inlet.shape",
         "'circle' is a 3D inlet but dimension is 2", "'segment' or 'geometry'"},
        {head_with("inlet:\n  shape: geometry\n  velocity: 9\n"), "bad.yaml:10:10", "inlet.shape",
         "geometry.file is not set", "Set geometry.file"},
        {head_with("inlet:\n  shape: segment\n  centre: [0, 0]\n  width: 0.01\n  velocity: 9\n"), "bad.yaml:9:1",
         "inlet.normal", "must be a non-zero direction into the cavity", "normal: [1, 0]"},
        {head_with("inlet:\n  shape: segment\n  normal: [1, 0]\n  velocity: 9\n"), "bad.yaml:9:1", "inlet.width",
         "must be above 0 for a segment inlet", "gate width"},
    });
}

TEST(CaseReaderErrors, GeometryFileMustSuitTheDimension) {
    const std::string dir = std::string(SPHCAST_SOURCE_DIR) + "/cases/";
    const std::string text = head_with("geometry:\n  file: geometry/die_model1.stl\ninlet:\n  shape: geometry\n  velocity: 9\n");
    try {
        read_case_text(text, dir + "bad.yaml");
        ADD_FAILURE() << "an STL in a 2D case was accepted";
    } catch (const InputError& e) {
        expect_message(e.what(), dir + "bad.yaml:10:9", "geometry.file", "a 2D case reads a DXF drawing (got '.stl')",
                       "dimension: 3");
    }
}

}  // namespace
}  // namespace sphcast
