// Inputs the fuzz targets found that broke a reader's contract (read, or throw InputError
// naming the file), each kept as the smallest file that showed it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "../fuzz/stl_target.hpp"
#include "../support/temp_dir.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/dxf.hpp"
#include "sphcast/geometry/stl.hpp"

namespace sphcast {
namespace {

namespace fs = std::filesystem;

fs::path write(const test::TempDir& dir, const std::string& name, const std::string& bytes) {
    const fs::path file = dir.path() / name;
    std::ofstream(file, std::ios::binary) << bytes;
    return file;
}

// The message of the InputError `read` throws; fails the test on anything else.
template <typename Read>
std::string input_error_of(Read read) {
    try {
        read();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
}

// A geometry file name of 300 characters: stat fails with ENAMETOOLONG, and the reader let
// the std::filesystem_error through.
TEST(FuzzRegression, CaseWithOverlongGeometryPathThrowsInputError) {
    const std::string label = std::string(SPHCAST_SOURCE_DIR) + "/cases/s_channel_2d.yaml";
    std::ifstream in(label);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string shipped = "geometry/s_channel_2d.dxf";
    ASSERT_NE(text.find(shipped), std::string::npos);
    text.replace(text.find(shipped), shipped.size(), std::string(300, 'a'));
    const std::string message = input_error_of([&] { read_case_text(text, label); });
    EXPECT_EQ(message.rfind(label + ":", 0), 0u) << message;
    EXPECT_NE(message.find("key 'geometry.file': cannot use the path"), std::string::npos) << message;
    EXPECT_NE(message.find("File name too long"), std::string::npos) << message;
}

const std::string entities_head = "0\nSECTION\n2\nENTITIES\n";
const std::string entities_tail = "0\nENDSEC\n0\nEOF\n";

// The inlet made an LWPOLYLINE without vertices: inlet_segment read front() of no points (a crash).
TEST(FuzzRegression, DxfInletWithoutPointsThrowsInputError) {
    const test::TempDir dir("fuzz-regression");
    const fs::path file = write(dir, "inlet.dxf",
                                entities_head + "0\nCIRCLE\n8\nWALL\n10\n0\n20\n0\n40\n10\n" +
                                    "0\nLWPOLYLINE\n8\nINLET\n10\n-20\n20\n0\n" + entities_tail);
    const std::string message = input_error_of([&] { read_dxf_outline(file); });
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("has 0 points"), std::string::npos) << message;
}

// dxflib allocated the 2^31 - 1 vertices announced and threw std::bad_alloc.
TEST(FuzzRegression, DxfVertexCountBeyondTheFileThrowsInputError) {
    const test::TempDir dir("fuzz-regression");
    const fs::path file =
        write(dir, "count.dxf", entities_head + "0\nLWPOLYLINE\n8\nWALL\n90\n2147483647\n10\n0\n20\n0\n" + entities_tail);
    const std::string message = input_error_of([&] { read_dxf_outline(file); });
    EXPECT_NE(message.find(file.string() + ": line 10: the LWPOLYLINE count in group 90 is 2147483647"),
              std::string::npos)
        << message;
}

// Radius 1e12 mm at the default chord tolerance: 22 million points, a second and 350 MB;
// 1e13 took minutes.
TEST(FuzzRegression, DxfHugeArcThrowsInputErrorQuickly) {
    const test::TempDir dir("fuzz-regression");
    const fs::path file = write(dir, "arc.dxf",
                                entities_head + "0\nARC\n8\nWALL\n10\n0\n20\n0\n40\n1e13\n50\n0\n51\n180\n" + entities_tail);
    const auto start = std::chrono::steady_clock::now();
    const std::string message = input_error_of([&] { read_dxf_outline(file); });
    EXPECT_NE(message.find("an arc of radius"), std::string::npos) << message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

// A start parameter of 1e300: adding turns to the end parameter until it passed the start never ended.
TEST(FuzzRegression, DxfEllipseWithHugeParameterEnds) {
    const test::TempDir dir("fuzz-regression");
    const fs::path file = write(dir, "ellipse.dxf",
                                entities_head + "0\nELLIPSE\n8\nWALL\n10\n0\n20\n0\n11\n10\n21\n0\n40\n0.5\n41\n1e300\n42\n1\n" +
                                    entities_tail);
    const std::string message = input_error_of([&] { read_dxf_outline(file); });
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
}

// A NaN corner made the weld's lexicographic sort compare inconsistently (undefined behaviour).
TEST(FuzzRegression, StlWithNanCornerThrowsInputError) {
    const test::TempDir dir("fuzz-regression");
    std::string bytes = fuzz::binary_cube();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(bytes.data() + 84 + 12, &nan, sizeof nan);
    const fs::path file = write(dir, "nan.stl", bytes);
    const std::string message = input_error_of([&] { read_stl(file); });
    EXPECT_NE(message.find(file.string() + ": STL vertex 1 has a coordinate that is not a finite number"),
              std::string::npos)
        << message;
}

// FLT_MAX welded at 1e-9: the grid cell index did not fit in int64 (undefined behaviour,
// seen by UBSan in `make sanitize`).
TEST(FuzzRegression, StlWeldOfHugeCoordinateIsDefined) {
    const test::TempDir dir("fuzz-regression");
    std::string bytes = fuzz::binary_cube();
    const float huge = std::numeric_limits<float>::max();
    std::memcpy(bytes.data() + 84 + 12, &huge, sizeof huge);
    const fs::path file = write(dir, "huge.stl", bytes);
    CadOptions options;
    options.weld_tolerance = 1e-9;
    const std::string message = input_error_of([&] { read_cad(file, options); });
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
}

}  // namespace
}  // namespace sphcast
