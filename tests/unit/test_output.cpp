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

#ifndef SPHCAST_SOURCE_DIR
#error "SPHCAST_SOURCE_DIR must name the source tree (the project's CMake defines it for tests)"
#endif

#include "../support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace sphcast;

namespace {

// A fresh folder per test, removed with everything in it afterwards.
using test::TempDir;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// Runs a shell command and returns its stdout; fails the test if it exits non-zero.
std::string command_output(const std::string& command) {
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) ADD_FAILURE() << "cannot run " << command;
    if (!pipe) return {};
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
    EXPECT_EQ(::pclose(pipe), 0) << command << "\n" << out;
    return out;
}

std::string vtk_tool(const fs::path& file) {
    return command_output("/usr/bin/python3 " SPHCAST_SOURCE_DIR "/tests/tools/read_vtu.py '" + file.string() + "'");
}

// What VTK read from a .vtu file, as printed by read_vtu.py.
struct VtkView {
    long points = -1;
    long cells = -1;
    std::vector<double> cell_types;
    std::map<std::string, int> components;
    std::map<std::string, std::vector<double>> arrays;  // point data and "Points"
    std::map<std::string, std::vector<double>> fields;  // field data
};

std::vector<double> rest_as_numbers(std::istringstream& in) {
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

VtkView read_with_vtk(const fs::path& file) {
    VtkView view;
    std::istringstream lines(vtk_tool(file));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string tag, name;
        in >> tag;
        if (tag == "points") in >> view.points;
        else if (tag == "cells") in >> view.cells;
        else if (tag == "celltypes") view.cell_types = rest_as_numbers(in);
        else if (tag == "array" || tag == "field") {
            in >> name >> view.components[name];
            (tag == "array" ? view.arrays : view.fields)[name] = rest_as_numbers(in);
        }
    }
    return view;
}

// Distinct values in every field, with ids that differ from the index as after a cell sort.
template <int D>
ParticleSet<D> sample_particles(std::size_t n) {
    ParticleSet<D> p;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int a = 0; a < D; ++a) {
            x[a] = 0.25f * i + 0.001f * (a + 1);
            v[a] = -1.5f * i + 0.1f * a;
        }
        const std::size_t k = p.add(static_cast<Kind>(i % 4), x, v, 0.01f * (i + 1), 1000.0f + 3.3f * i);
        p.pressure[k] = 101325.0f + 17.7f * i;
        p.velocity_half[k] = Vec<D>::zero();  // must not be the velocity written
        p.id[k] = static_cast<std::uint32_t>(1000 + 7 * (n - i));
    }
    return p;
}

// The padded 3-component form VTK should report for a field of D-vectors.
template <int D>
std::vector<double> as_xyz(const std::vector<Vec<D>>& v) {
    std::vector<double> out;
    for (const auto& x : v)
        for (int a = 0; a < 3; ++a) out.push_back(a < D ? x[a] : 0.0);
    return out;
}

template <typename T>
std::vector<double> as_doubles(const std::vector<T>& v) {
    std::vector<double> out;
    for (const T& x : v) out.push_back(static_cast<double>(x));
    return out;
}

template <int D>
void expect_vtk_reads_back(std::size_t n) {
    TempDir dir;
    const ParticleSet<D> p = sample_particles<D>(n);
    const double time = 0.1;  // not a float: checks TimeValue is stored as Float64
    write_vtu(dir / "snap.vtu", p, time);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"snap.vtu"});

    const VtkView v = read_with_vtk(dir / "snap.vtu");
    EXPECT_EQ(v.points, static_cast<long>(n));
    EXPECT_EQ(v.cells, static_cast<long>(n));
    EXPECT_EQ(v.cell_types, std::vector<double>(n, 1.0));  // VTK_VERTEX
    EXPECT_EQ(v.components.at("Points"), 3);
    EXPECT_EQ(v.components.at("velocity"), 3);
    EXPECT_EQ(v.arrays.at("Points"), as_xyz<D>(p.position));
    EXPECT_EQ(v.arrays.at("velocity"), as_xyz<D>(p.velocity));
    EXPECT_EQ(v.arrays.at("pressure"), as_doubles(p.pressure));
    EXPECT_EQ(v.arrays.at("density"), as_doubles(p.density));
    EXPECT_EQ(v.arrays.at("mass"), as_doubles(p.mass));
    EXPECT_EQ(v.arrays.at("kind"), as_doubles(p.kind));
    EXPECT_EQ(v.arrays.at("id"), as_doubles(p.id));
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

TEST(OutputVtu, ShortFieldIsRejected) {
    ParticleSet<2> p = sample_particles<2>(3);
    p.density.pop_back();
    EXPECT_THROW(vtu_document(p, 0.0), std::logic_error);
}

TEST(OutputPvd, VtkLoadsEveryListedSnapshot) {
    TempDir dir;
    fs::create_directories(dir / "snapshots");
    const std::vector<double> times = {0.0, 0.1, 0.30000000000000004};
    const std::vector<std::string> files = {"snapshots/s0.vtu", "snapshots/s1.vtu", "snapshots/a&b <1>.vtu"};
    PvdIndex index;
    for (std::size_t k = 0; k < times.size(); ++k) {
        write_vtu(dir / files[k], sample_particles<2>(k + 2), times[k]);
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
