// Output writers. VTU and PVD files are read back by VTK itself (tests/tools/read_vtu.py
// under Debian's /usr/bin/python3 with python3-vtk9) and JSON by Python's json module, so
// these tests check what real readers see rather than our own idea of the formats.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sphcast/core/error.hpp"
#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/csv.hpp"
#include "sphcast/output/json.hpp"
#include "sphcast/output/memory.hpp"
#include "sphcast/output/pvd.hpp"
#include "sphcast/output/vtu.hpp"
#include "sphcast/physics/flow_fields.hpp"

#ifndef SPHCAST_SOURCE_DIR
#error "SPHCAST_SOURCE_DIR must name the source tree (the project's CMake defines it for tests)"
#endif

#include "../support/temp_dir.hpp"
#include "../support/vtk_reader.hpp"

namespace fs = std::filesystem;
using namespace sphcast;

namespace {

// A fresh folder per test, removed with everything in it afterwards.
using test::TempDir;
using test::command_output;
using test::read_with_vtk;
using test::VtkView;
using test::vtk_tool;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// Particles of all kinds (by index: fluid, wall, inlet virtual, inlet control) in the groups
// of the paper's scheme, with distinct values in every field and ids that differ from the
// index as after a cell sort; `kind` is what the VTU's "kind" array must hold.
template <int D>
struct Sample {
    Particles<D> p;
    std::vector<double> kind;
};

template <int D>
Sample<D> sample_particles(std::size_t n) {
    Sample<D> s;
    Particles<D>& p = s.p;
    declare_flow_fields(p, FlowFieldOptions{});
    std::vector<double> fluid_kinds, inlet_kinds, wall_kinds;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int a = 0; a < D; ++a) {
            x[a] = 0.25f * i + 0.001f * (a + 1);
            v[a] = -1.5f * i + 0.1f * a;
        }
        const Kind kind = static_cast<Kind>(i % 4);
        ParticleGroup& g = kind == Kind::fluid ? p.fluid : kind == Kind::wall ? p.wall : p.inlet;
        (kind == Kind::fluid ? fluid_kinds : kind == Kind::wall ? wall_kinds : inlet_kinds).push_back(double(kind));
        const std::size_t k = g.append();
        vector_field<D>(g, "position").set(k, x);
        vector_field<D>(g, "velocity").set(k, v);
        g.scalar("mass")[k] = 0.01f * (i + 1);
        g.scalar("density")[k] = 1000.0f + 3.3f * i;
        g.scalar("pressure")[k] = 101325.0f + 17.7f * i;
        integer_field<std::uint32_t>(g, "id")[k] = static_cast<std::uint32_t>(1000 + 7 * (n - i));
        if (kind == Kind::fluid) vector_field<D>(g, "velocity_half").set(k, Vec<D>::zero());  // must not be the velocity written
        if (kind == Kind::wall) vector_field<D>(g, "wall_normal").set(k, v);                    // not an output field
        if (kind == Kind::inlet_control) g.scalar("control_row")[k] = 1;
    }
    p.next_id = std::uint32_t(1000 + 7 * (n + 1));
    for (const auto* k : {&fluid_kinds, &inlet_kinds, &wall_kinds}) s.kind.insert(s.kind.end(), k->begin(), k->end());
    return s;
}

// A field over the groups in VTU order (fluid, inlet, walls) as VTK should report it: D-vectors
// padded to 3 components; zeros for the particles of a group that lacks the field.
template <int D>
std::vector<double> in_vtu_order(const Particles<D>& p, const std::string& name, int components) {
    std::vector<double> out;
    p.for_each_group([&](const ParticleGroup& g) {
        const bool has = g.has(name);
        for (std::size_t i = 0; i < g.size(); ++i)
            for (int k = 0; k < (components == D ? 3 : components); ++k) {
                double x = 0;
                if (has && k < components) {
                    const Column& c = g.column(g.id(name), k);
                    x = g.spec(g.id(name)).type == FieldType::u32 ? double(c.as<std::uint32_t>()[i]) : double(c.as<float>()[i]);
                }
                out.push_back(x);
            }
    });
    return out;
}

template <int D>
void expect_vtk_reads_back(std::size_t n) {
    TempDir dir;
    const Sample<D> s = sample_particles<D>(n);
    const Particles<D>& p = s.p;
    ASSERT_EQ(p.size(), n);
    const double time = 0.1;  // not a float: checks TimeValue is stored as Float64
    write_vtu(dir / "snap.vtu", p, time);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"snap.vtu"});

    const VtkView v = read_with_vtk(dir / "snap.vtu");
    EXPECT_EQ(v.points, static_cast<long>(n));
    EXPECT_EQ(v.cells, static_cast<long>(n));
    EXPECT_EQ(v.cell_types, std::vector<double>(n, 1.0));  // VTK_VERTEX
    EXPECT_EQ(v.components.at("Points"), 3);
    EXPECT_EQ(v.components.at("velocity"), 3);
    EXPECT_EQ(v.arrays.at("Points"), in_vtu_order(p, "position", D));
    EXPECT_EQ(v.arrays.at("velocity"), in_vtu_order(p, "velocity", D));
    EXPECT_EQ(v.arrays.at("pressure"), in_vtu_order(p, "pressure", 1));
    EXPECT_EQ(v.arrays.at("density"), in_vtu_order(p, "density", 1));
    EXPECT_EQ(v.arrays.at("mass"), in_vtu_order(p, "mass", 1));
    EXPECT_EQ(v.arrays.at("kind"), s.kind);
    EXPECT_EQ(v.arrays.at("id"), in_vtu_order(p, "id", 1));
    EXPECT_EQ(v.arrays.size(), 7u);
    EXPECT_EQ(v.fields.at("TimeValue"), std::vector<double>{time});
}

}  // namespace

TEST(OutputAtomicFile, ReplacesContentAndLeavesNoTemporary) {
    TempDir dir;
    write_file_atomic(dir / "f.txt", "old content");
    write_file_atomic(dir / "f.txt", "new");
    EXPECT_EQ(read_text(dir / "f.txt"), "new");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"f.txt"});
}

TEST(OutputAtomicFile, ConcurrentReaderOnlySeesWholeFiles) {
    TempDir dir;
    const fs::path target = dir / "f.bin";
    const std::string a(256 * 1024, 'a'), b(128 * 1024, 'b');
    write_file_atomic(target, a);

    std::atomic<bool> done{false};
    int reads = 0, torn = 0;
    std::thread reader([&] {
        while (!done) {
            const std::string s = read_text(target);
            ++reads;
            torn += (s != a && s != b);
        }
    });
    for (int i = 0; i < 200; ++i) write_file_atomic(target, i % 2 ? a : b);
    done = true;
    reader.join();
    EXPECT_GT(reads, 0);
    EXPECT_EQ(torn, 0) << "of " << reads << " reads";
    EXPECT_EQ(dir.names(), std::vector<std::string>{"f.bin"});
}

TEST(OutputAtomicFile, MissingFolderThrowsRunErrorNamingPath) {
    TempDir dir;
    const fs::path target = dir / "no-such-folder" / "f.txt";
    try {
        write_file_atomic(target, "x");
        FAIL() << "no exception";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
}

// A write that fails part-way (here: the file-size limit) keeps the old file and cleans up.
TEST(OutputAtomicFile, FailedWriteKeepsOldContent) {
    TempDir dir;
    const fs::path target = dir / "f.txt";
    write_file_atomic(target, "old");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);  // make oversize writes fail with EFBIG instead of killing us
        const rlimit limit{4096, 4096};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            write_file_atomic(target, std::string(1 << 20, 'x'));
        } catch (const RunError& e) {
            ::_exit(std::string(e.what()).find("File too large") != std::string::npos ? 0 : 3);
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no exception, 2: not RunError, 3: reason missing";
    EXPECT_EQ(read_text(target), "old");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"f.txt"});
}

TEST(OutputVtu, VtkReadsBack2D) { expect_vtk_reads_back<2>(6); }

TEST(OutputVtu, VtkReadsBack3D) { expect_vtk_reads_back<3>(5); }

TEST(OutputVtu, VtkReadsEmptySet) { expect_vtk_reads_back<3>(0); }

// A group's columns cannot differ in length, so what can go wrong is a field missing from
// the snapshot: every output field of every group reaches it, a field one group lacks with
// zeros for that group's particles, and no field that is not for output.
TEST(OutputVtu, EveryGroupsOutputFieldsAreWritten) {
    TempDir dir;
    Sample<2> s = sample_particles<2>(9);
    Particles<2>& p = s.p;
    p.fluid.declare({"temperature", FieldType::f32, 1, FieldRole::state, true, ""});
    p.wall.declare({"heat_flux", FieldType::f32, 2, FieldRole::derived, true, ""});
    for (std::size_t i = 0; i < p.fluid.size(); ++i) p.fluid.scalar("temperature")[i] = 600.0f + 1.5f * i;
    for (std::size_t i = 0; i < p.wall.size(); ++i) vector_field<2>(p.wall, "heat_flux").set(i, {{-3.0f * i, 2.0f + i}});
    ASSERT_TRUE(p.fluid.size() > 0 && p.inlet.size() > 0 && p.wall.size() > 0);
    write_vtu(dir / "snap.vtu", p, 0.0);

    const VtkView v = read_with_vtk(dir / "snap.vtu");
    std::size_t outputs = 0;
    p.for_each_group([&](const ParticleGroup& g) {
        for (const FieldSpec& f : g.fields()) {
            const std::string name = f.name == "position" ? "Points" : f.name;
            if (!f.output) {
                EXPECT_EQ(v.arrays.count(name), 0u) << g.name() << "." << f.name << " is not an output field";
                continue;
            }
            ++outputs;
            ASSERT_EQ(v.arrays.count(name), 1u) << g.name() << "." << f.name << " is missing";
            EXPECT_EQ(v.arrays.at(name), in_vtu_order(p, f.name, f.components)) << name;
        }
    });
    EXPECT_EQ(outputs, 3u * 6 + 2);  // position, velocity, density, pressure, mass, id of each group, and the two above
    EXPECT_EQ(v.components.at("temperature"), 1);
    EXPECT_EQ(v.components.at("heat_flux"), 3);
    // The values as written, not only as the writer's own ordering gives them back.
    const std::vector<double>& t = v.arrays.at("temperature");
    ASSERT_EQ(t.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(t[i], i < p.fluid.size() ? 600.0f + 1.5f * i : 0.0) << i;
    const std::vector<double>& q = v.arrays.at("heat_flux");
    const std::size_t first_wall = p.fluid.size() + p.inlet.size();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool wall = i >= first_wall;
        const double k = double(i - (wall ? first_wall : 0));
        EXPECT_EQ(q[3 * i], wall ? -3.0f * float(k) : 0.0) << i;
        EXPECT_EQ(q[3 * i + 1], wall ? 2.0f + float(k) : 0.0) << i;
        EXPECT_EQ(q[3 * i + 2], 0.0) << i;
    }
    EXPECT_EQ(v.arrays.size(), 9u);
}

TEST(OutputPvd, VtkLoadsEveryListedSnapshot) {
    TempDir dir;
    fs::create_directories(dir / "snapshots");
    const std::vector<double> times = {0.0, 0.1, 0.30000000000000004};
    const std::vector<std::string> files = {"snapshots/s0.vtu", "snapshots/s1.vtu", "snapshots/a&b <1>.vtu"};
    PvdIndex index;
    for (std::size_t k = 0; k < times.size(); ++k) {
        write_vtu(dir / files[k], sample_particles<2>(k + 2).p, times[k]);
        index.add(times[k], files[k]);
        index.write(dir / "run.pvd");
    }
    EXPECT_EQ(dir.names(), (std::vector<std::string>{"run.pvd", "snapshots"}));

    std::istringstream lines(vtk_tool(dir / "run.pvd"));
    std::size_t k = 0;
    for (std::string line; std::getline(lines, line); ++k) {
        ASSERT_LT(k, times.size()) << line;
        std::istringstream in(line);
        std::string tag, time_text, file;
        long points = -1;
        in >> tag >> time_text >> points;
        std::getline(in >> std::ws, file);
        EXPECT_EQ(tag, "dataset");
        EXPECT_EQ(std::stod(time_text), times[k]);  // the time survives exactly
        EXPECT_EQ(file, files[k]);
        EXPECT_EQ(points, static_cast<long>(k + 2));
    }
    EXPECT_EQ(k, times.size());
}

TEST(OutputCsv, TextFormat) {
    CsvTable t({"time", "x"});
    t.add_row({0.0, 0.5});
    t.add_row({1.0 / 3.0, -2.5e-12});
    EXPECT_EQ(t.text(), "time,x\n0,0.5\n0.3333333333,-2.5e-12\n");
}

TEST(OutputCsv, RoundTrip) {
    TempDir dir;
    const std::vector<std::string> columns = {"time", "kinetic_energy", "fill_fraction"};
    CsvTable t(columns);
    t.add_row({0.0, 1.25e-7, 0.0});
    t.add_row({0.1, 123456.789, 0.5});
    t.add_row({2.0 / 3.0, -4.0, std::numeric_limits<double>::infinity()});
    t.write(dir / "t.csv");

    std::vector<std::string> header;
    const auto rows = read_csv_numbers(dir / "t.csv", &header);
    EXPECT_EQ(header, columns);
    ASSERT_EQ(rows.size(), t.rows().size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        ASSERT_EQ(rows[r].size(), columns.size());
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const double want = t.rows()[r][c];
            if (std::isfinite(want)) EXPECT_NEAR(rows[r][c], want, 1e-10 * std::abs(want)) << r << "," << c;
            else EXPECT_EQ(rows[r][c], want);
        }
    }
    EXPECT_EQ(rows[1][0], 0.1);  // values with at most 10 significant digits come back exactly
}

TEST(OutputCsv, RowSizeAndColumnNamesAreChecked) {
    CsvTable t({"a", "b"});
    EXPECT_THROW(t.add_row({1.0}), std::invalid_argument);
    EXPECT_THROW(t.add_row({1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_TRUE(t.rows().empty());
    EXPECT_THROW(CsvTable({"a,b"}), std::invalid_argument);
}

TEST(OutputCsv, BadInputNamesFileAndLine) {
    TempDir dir;
    const auto expect_error = [&](const std::string& text, const std::string& where, const std::string& what) {
        const fs::path file = dir / "bad.csv";
        write_text(file, text);
        try {
            read_csv_numbers(file);
            ADD_FAILURE() << "no exception for " << text;
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(file.string() + ":" + where), std::string::npos) << msg;
            EXPECT_NE(msg.find(what), std::string::npos) << msg;
        }
    };
    expect_error("t,x\n0,1\n\n0.5,abc\n", "4:", "'abc'");
    expect_error("t,x\n0,1.5x\n", "2:", "'1.5x'");
    expect_error("t,x\n0,\n", "2:", "bad number");
    expect_error("t,x\n0,1,2\n", "2:", "3 fields");
    expect_error("", "1:", "header");
    EXPECT_THROW(read_csv_numbers(dir / "missing.csv"), InputError);
}

TEST(OutputCsv, ReadsWindowsLineEndingsAndSpaces) {
    TempDir dir;
    write_text(dir / "w.csv", "t, x\r\n 1 , 2.5\r\n");
    std::vector<std::string> header;
    const auto rows = read_csv_numbers(dir / "w.csv", &header);
    EXPECT_EQ(header, (std::vector<std::string>{"t", "x"}));
    EXPECT_EQ(rows, (std::vector<std::vector<double>>{{1.0, 2.5}}));
}

TEST(OutputJson, KeepsInsertionOrderAndTypes) {
    JsonObject inner;
    inner.set("n", 3).set("ok", true);
    JsonObject o;
    o.set("zeta", 2.5)
        .set("alpha", std::size_t{18446744073709551615u})
        .set("count", -12LL)
        .set("name", "case A")
        .set("flag", false)
        .set("inner", inner)
        .set("empty", JsonObject{});
    o.set("zeta", 0.1);  // replaced in place
    EXPECT_EQ(o.text(),
              "{\n"
              "  \"zeta\": 0.1,\n"
              "  \"alpha\": 18446744073709551615,\n"
              "  \"count\": -12,\n"
              "  \"name\": \"case A\",\n"
              "  \"flag\": false,\n"
              "  \"inner\": {\n"
              "    \"n\": 3,\n"
              "    \"ok\": true\n"
              "  },\n"
              "  \"empty\": {}\n"
              "}");
    EXPECT_EQ(o.text(0),
              "{\"zeta\":0.1,\"alpha\":18446744073709551615,\"count\":-12,\"name\":\"case A\","
              "\"flag\":false,\"inner\":{\"n\":3,\"ok\":true},\"empty\":{}}");
}

TEST(OutputJson, NonFiniteIsNullAndObjectCanHoldItself) {
    JsonObject o;
    o.set("nan", std::nan("")).set("inf", -std::numeric_limits<double>::infinity()).set("tiny", 5e-324);
    o.set("copy", o);
    EXPECT_EQ(o.text(0), "{\"nan\":null,\"inf\":null,\"tiny\":5e-324,\"copy\":{\"nan\":null,\"inf\":null,\"tiny\":5e-324}}");
}

// Python's json module parses the file and, dumped back in the same style, gives our text.
TEST(OutputJson, EscapingParsesWithPython) {
    TempDir dir;
    JsonObject o;
    o.set("quote\"back\\slash", "line\nbreak\ttab\r\b\f\x01\x1f caf\xc3\xa9 / end");
    o.set("x", 1e20).set("y", 0.1 + 0.2).set("nested", JsonObject{}.set("k\n", "v"));
    EXPECT_EQ(o.text(0),
              R"({"quote\"back\\slash":"line\nbreak\ttab\r\b\f\u0001\u001f caf)" "\xc3\xa9" R"( / end",)"
              R"("x":1e+20,"y":0.30000000000000004,"nested":{"k\n":"v"}})");
    o.write(dir / "o.json");
    EXPECT_EQ(read_text(dir / "o.json").back(), '\n');
    const std::string dumped = command_output(
        "PYTHONIOENCODING=utf-8 /usr/bin/python3 -c 'import json,sys; "
        "print(json.dumps(json.load(open(sys.argv[1], encoding=\"utf-8\")), ensure_ascii=False, "
        "separators=(\",\", \":\")))' '" + (dir / "o.json").string() + "'");
    EXPECT_EQ(dumped, o.text(0) + "\n");
}

TEST(OutputMemory, PeakResidentCoversATouchedAllocation) {
    const std::size_t size = std::size_t{64} << 20;
    std::vector<char> big(size, 1);
    volatile char sink = big[size / 2];
    (void)sink;
    const std::size_t peak = peak_resident_bytes();
    EXPECT_GE(peak, size);
    EXPECT_LT(peak, std::size_t{1} << 40);
}
