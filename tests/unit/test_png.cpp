// PNG pictures. Every picture test reads the file back with cairo's own PNG reader and
// checks pixels where the layout says a disc, a cell or the colour bar must be.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <cairo.h>
#include <unistd.h>

#include "sphcast/core/error.hpp"
#include "sphcast/pictures/colour_map.hpp"
#include "sphcast/pictures/picture_layout.hpp"
#include "sphcast/pictures/png.hpp"
#include "sphcast/pictures/projection.hpp"

#include "../support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace sphcast;

namespace {

using test::TempDir;

struct Rgb {
    int r = 0, g = 0, b = 0;
};

// A PNG decoded by cairo, pixels as 8-bit RGB.
class Image {
public:
    explicit Image(const fs::path& path) {
        cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
        ok_ = cairo_surface_status(s) == CAIRO_STATUS_SUCCESS;
        if (ok_) {
            width_ = cairo_image_surface_get_width(s);
            height_ = cairo_image_surface_get_height(s);
            const int stride = cairo_image_surface_get_stride(s);
            const unsigned char* data = cairo_image_surface_get_data(s);
            for (int y = 0; y < height_; ++y) {
                const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::size_t(y) * stride);
                pixels_.insert(pixels_.end(), row, row + width_);
            }
        }
        cairo_surface_destroy(s);
    }

    bool ok() const { return ok_; }
    int width() const { return width_; }
    int height() const { return height_; }

    // The pixel that contains the continuous pixel coordinate p.
    Rgb at(const Vec2d& p) const { return at(int(std::floor(p[0])), int(std::floor(p[1]))); }
    Rgb at(int x, int y) const {
        const std::uint32_t v = pixels_.at(std::size_t(y) * width_ + x);
        return {int(v >> 16 & 0xff), int(v >> 8 & 0xff), int(v & 0xff)};
    }

private:
    bool ok_ = false;
    int width_ = 0, height_ = 0;
    std::vector<std::uint32_t> pixels_;
};

::testing::AssertionResult near_colour(const Rgb& got, const Colour& want, int tolerance = 3) {
    const Rgb w{int(std::lround(want.r * 255)), int(std::lround(want.g * 255)), int(std::lround(want.b * 255))};
    if (std::abs(got.r - w.r) <= tolerance && std::abs(got.g - w.g) <= tolerance && std::abs(got.b - w.b) <= tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "pixel (" << got.r << ", " << got.g << ", " << got.b << "), expected ("
                                         << w.r << ", " << w.g << ", " << w.b << ") +- " << tolerance;
}

constexpr Colour white{1, 1, 1};

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

double fraction(const ValueRange& r, double v) { return (v - r.min) / (r.max - r.min); }

// CIE L* of an sRGB colour: the lightness a reader perceives.
double lightness(const Colour& c) {
    const auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    const double y = 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
    return y > 0.008856 ? 116 * std::cbrt(y) - 16 : 903.3 * y;
}

// One disc of value 0.25 at (0.3, 0.2) in an explicit box [0, 1] x [0, 0.5], range [0, 1].
PlotFrame one_disc_frame() {
    PlotFrame f;
    f.discs = {{0.3, 0.2, 0.25}};
    f.disc_radius = 0.05;
    f.vmin = 0.0;
    f.vmax = 1.0;
    f.value_label = "speed [m/s]";
    f.title = "t = 7.15 ms   fill 23.4 %";
    return f;
}

PictureOptions unit_box_options(int width = 600) {
    PictureOptions o;
    o.width_px = width;
    o.world = WorldBox{0, 1, 0, 0.5};
    return o;
}

}  // namespace

TEST(PngColourMap, SequentialEndsClampingAndRisingLightness) {
    const ColourMap map;
    EXPECT_NEAR(map.map(0).r, 0.267, 1e-9);
    EXPECT_NEAR(map.map(0).b, 0.329, 1e-9);
    EXPECT_GT(map.map(1).r, 0.95);
    EXPECT_GT(map.map(1).g, 0.85);
    EXPECT_LT(map.map(1).b, 0.2);
    EXPECT_EQ(map.map(-3).g, map.map(0).g);
    EXPECT_EQ(map.map(7).g, map.map(1).g);
    EXPECT_EQ(map.map(std::nan("")).r, map.map(0).r);
    double previous = -1;
    for (int i = 0; i <= 200; ++i) {
        const double l = lightness(map.map(i / 200.0));
        EXPECT_GT(l, previous) << "at t = " << i / 200.0;
        previous = l;
    }
}

TEST(PngColourMap, DivergingIsBlueGreyRed) {
    const ColourMap map{ColourScale::diverging};
    const Colour lo = map.map(0), mid = map.map(0.5), hi = map.map(1);
    EXPECT_GT(lo.b, lo.r + 0.4);
    EXPECT_GT(hi.r, hi.b + 0.4);
    EXPECT_NEAR(mid.r, mid.g, 1e-9);
    EXPECT_NEAR(mid.g, mid.b, 1e-9);
    EXPECT_GT(lightness(mid), lightness(lo) + 30);
    EXPECT_GT(lightness(mid), lightness(hi) + 30);
    EXPECT_NEAR(lightness(lo), lightness(hi), 5.0);
}

TEST(PngRange, PercentilesExplicitBoundsAndDegenerateData) {
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(i);
    const ValueRange r = robust_range(v, std::nullopt, std::nullopt);
    EXPECT_DOUBLE_EQ(r.min, 1.0);
    EXPECT_DOUBLE_EQ(r.max, 99.0);

    std::vector<double> spiky(1000, 0.5);
    for (int i = 0; i < 1000; ++i) spiky[i] = i / 999.0;
    spiky.push_back(1e6);
    spiky.push_back(std::nan(""));
    spiky.push_back(-std::numeric_limits<double>::infinity());
    const ValueRange robust = robust_range(spiky, std::nullopt, std::nullopt);
    EXPECT_NEAR(robust.min, 0.01, 0.002);
    EXPECT_NEAR(robust.max, 0.99, 0.002);

    const ValueRange given = robust_range(v, -5.0, std::nullopt);
    EXPECT_DOUBLE_EQ(given.min, -5.0);
    EXPECT_DOUBLE_EQ(given.max, 99.0);

    const ValueRange flat = robust_range({3, 3, 3}, std::nullopt, std::nullopt);
    EXPECT_LT(flat.min, 3.0);
    EXPECT_GT(flat.max, 3.0);
    const ValueRange none = robust_range({}, std::nullopt, std::nullopt);
    EXPECT_DOUBLE_EQ(none.min, 0.0);
    EXPECT_DOUBLE_EQ(none.max, 1.0);
    const ValueRange above = robust_range({1, 2}, 10.0, std::nullopt);
    EXPECT_DOUBLE_EQ(above.min, 10.0);
    EXPECT_GT(above.max, 10.0);
}

TEST(PngFrame, DiscAtItsPixelInItsColourOnWhite) {
    TempDir dir;
    const PlotFrame frame = one_disc_frame();
    const PictureOptions options = unit_box_options();
    write_frame_png(dir / "f.png", frame, options);
    const Image img(dir / "f.png");
    ASSERT_TRUE(img.ok());

    const PictureLayout layout = frame_layout(frame, options);
    EXPECT_EQ(img.width(), 600);
    EXPECT_EQ(img.width(), layout.width_px);
    EXPECT_EQ(img.height(), layout.height_px);
    ASSERT_EQ(layout.panels.size(), 1u);
    const PanelLayout& p = layout.panels[0];
    // Equal aspect: a 2:1 box gives a 2:1 plot rectangle.
    EXPECT_NEAR(p.plot.width, 2 * p.plot.height, 1e-9);
    EXPECT_NEAR(p.plot.width, p.px_per_world, 1e-9);
    EXPECT_GT(p.plot.width, 0.6 * img.width());
    EXPECT_LE(p.plot.x + p.plot.width, layout.colour_bar.x);

    const double s = p.px_per_world;
    const Vec2d centre{{p.plot.x + 0.3 * s, p.plot.y + (0.5 - 0.2) * s}};
    const Vec2d mapped = p.to_pixel({{0.3, 0.2}});
    EXPECT_NEAR(mapped[0], centre[0], 1e-9);
    EXPECT_NEAR(mapped[1], centre[1], 1e-9);

    const Colour expected = frame.colours.map(0.25);
    const double r = 0.05 * s;
    EXPECT_TRUE(near_colour(img.at(centre), expected));
    EXPECT_TRUE(near_colour(img.at({{centre[0] + 0.8 * r, centre[1]}}), expected));
    EXPECT_TRUE(near_colour(img.at({{centre[0], centre[1] - 0.8 * r}}), expected));
    EXPECT_TRUE(near_colour(img.at({{centre[0] + 1.3 * r, centre[1]}}), white, 0));
    EXPECT_TRUE(near_colour(img.at({{centre[0], centre[1] + 1.3 * r}}), white, 0));
    EXPECT_TRUE(near_colour(img.at(p.to_pixel({{0.8, 0.4}})), white, 0));
    EXPECT_TRUE(near_colour(img.at(2, img.height() - 2), white, 0));
    // The title is drawn above the plot.
    int dark = 0;
    for (int y = 0; y < int(p.plot.y); ++y)
        for (int x = 0; x < img.width() / 2; ++x) dark += img.at(x, y).g < 100;
    EXPECT_GT(dark, 20);
}

TEST(PngFrame, ColourBarFollowsTheMapFromBottomToTop) {
    TempDir dir;
    for (ColourScale scale : {ColourScale::sequential, ColourScale::diverging}) {
        PlotFrame frame = one_disc_frame();
        frame.colours.scale = scale;
        const PictureOptions options = unit_box_options();
        write_frame_png(dir / "f.png", frame, options);
        const Image img(dir / "f.png");
        ASSERT_TRUE(img.ok());
        const PixelRect bar = frame_layout(frame, options).colour_bar;
        ASSERT_GT(bar.height, 100);
        const int x = int(bar.x + 0.5 * bar.width);
        for (int k = 1; k <= 19; ++k) {
            const int y = int(bar.y + bar.height * (1.0 - k / 20.0));
            const double t = 1.0 - (y + 0.5 - bar.y) / bar.height;  // at the pixel's centre
            EXPECT_TRUE(near_colour(img.at(x, y), frame.colours.map(t))) << "at t = " << t;
        }
        // Left of the bar is background, not bar.
        EXPECT_TRUE(near_colour(img.at(int(bar.x) - 3, int(bar.y + 0.5 * bar.height)), white, 0));
    }
}

TEST(PngFrame, PainterDrawsNearDiscOverFar) {
    TempDir dir;
    const PictureOptions options = unit_box_options();
    PlotFrame frame = one_disc_frame();
    const PlotDisc near{0.5, 0.25, 0.0}, far{0.5, 0.25, 1.0};
    for (bool near_first : {true, false}) {
        frame.discs = near_first ? std::vector<PlotDisc>{near, far} : std::vector<PlotDisc>{far, near};
        frame.depth = near_first ? std::vector<double>{1.0, 5.0} : std::vector<double>{5.0, 1.0};
        write_frame_png(dir / "f.png", frame, options);
        const Image img(dir / "f.png");
        ASSERT_TRUE(img.ok());
        const Vec2d at = frame_layout(frame, options).panels[0].to_pixel({{0.5, 0.25}});
        EXPECT_TRUE(near_colour(img.at(at), frame.colours.map(0.0))) << "near disc listed first: " << near_first;
    }
    // Without depths the list order decides: the last disc is on top.
    frame.discs = {near, far};
    frame.depth.clear();
    write_frame_png(dir / "f.png", frame, options);
    const Vec2d at = frame_layout(frame, options).panels[0].to_pixel({{0.5, 0.25}});
    EXPECT_TRUE(near_colour(Image(dir / "f.png").at(at), frame.colours.map(1.0)));
}

TEST(PngFrame, ShadeWallsAndOutlines) {
    TempDir dir;
    PlotFrame frame = one_disc_frame();
    frame.discs = {{0.3, 0.2, 1.0}};
    frame.shade = {0.5};
    frame.walls = {{{0.7, 0.2}}};
    frame.outlines = {{{{0.0, 0.4}}, {{1.0, 0.4}}}};
    const PictureOptions options = unit_box_options(1800);
    write_frame_png(dir / "f.png", frame, options);
    const Image img(dir / "f.png");
    ASSERT_TRUE(img.ok());
    const PanelLayout p = frame_layout(frame, options).panels[0];
    const Colour yellow = frame.colours.map(1.0);
    EXPECT_TRUE(near_colour(img.at(p.to_pixel({{0.3, 0.2}})), {0.5 * yellow.r, 0.5 * yellow.g, 0.5 * yellow.b}));
    EXPECT_TRUE(near_colour(img.at(p.to_pixel({{0.7, 0.2}})), wall_colour));
    const Rgb line = img.at(p.to_pixel({{0.5, 0.4}}));
    EXPECT_LT(std::max({line.r, line.g, line.b}), 90);
}

TEST(PngFrame, AutomaticBoxAndRangeCoverTheContent) {
    TempDir dir;
    PlotFrame frame;
    // Listed from the far end so the disc at the origin is drawn last, on top of its neighbours.
    for (int i = 100; i >= 0; --i) frame.discs.push_back({0.01 * i, 0.0002 * i * i, double(i)});
    frame.disc_radius = 0.05;
    PictureOptions options;
    options.width_px = 800;
    write_frame_png(dir / "f.png", frame, options);
    const Image img(dir / "f.png");
    ASSERT_TRUE(img.ok());
    const PictureLayout layout = frame_layout(frame, options);
    EXPECT_DOUBLE_EQ(layout.range.min, 1.0);
    EXPECT_DOUBLE_EQ(layout.range.max, 99.0);
    const WorldBox& w = layout.panels[0].world;
    EXPECT_LT(w.xmin, -0.05);
    EXPECT_GT(w.xmax, 1.05);
    EXPECT_LT(w.ymin, -0.05);
    EXPECT_GT(w.ymax, 2.05);
    // The tall content is limited in height, and both ends are inside the plot.
    EXPECT_LE(img.height(), 2 * img.width());
    EXPECT_TRUE(near_colour(img.at(layout.panels[0].to_pixel({{0, 0}})), frame.colours.map(0.0)));
    EXPECT_TRUE(near_colour(img.at(layout.panels[0].to_pixel({{1, 2}})), frame.colours.map(1.0)));
}

TEST(PngGrid, CellsNanAndNeverFilledAtTheirPixels) {
    TempDir dir;
    GridImage grid;
    grid.nx = 4;
    grid.ny = 3;
    grid.origin = {{1.0, 2.0}};
    grid.cell = 0.5;
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) grid.values.push_back(i + 10.0 * j);
    grid.values[0] = std::nan("");                          // cell (0, 0)
    grid.values[2 * 4 + 3] = GridImage::never_filled;        // cell (3, 2)
    grid.vmin = 0.0;
    grid.vmax = 30.0;
    grid.value_label = "fill time [ms]";
    grid.title = "fill-time map";
    grid.outlines = {{{{1.0, 2.0}}, {{3.0, 2.0}}, {{3.0, 3.5}}, {{1.0, 3.5}}, {{1.0, 2.0}}}};
    PictureOptions options;
    options.width_px = 900;
    write_grid_png(dir / "g.png", grid, options);
    const Image img(dir / "g.png");
    ASSERT_TRUE(img.ok());
    const PictureLayout layout = grid_layout(grid, options);
    EXPECT_EQ(img.width(), layout.width_px);
    EXPECT_EQ(img.height(), layout.height_px);
    const PanelLayout& p = layout.panels[0];
    const auto centre = [&](int i, int j) { return p.to_pixel({{1.0 + (i + 0.5) * 0.5, 2.0 + (j + 0.5) * 0.5}}); };
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const double v = grid.values[j * 4 + i];
            if (!std::isfinite(v)) continue;
            EXPECT_TRUE(near_colour(img.at(centre(i, j)), grid.colours.map(v / 30.0))) << "cell " << i << ", " << j;
        }
    EXPECT_TRUE(near_colour(img.at(centre(0, 0)), white, 0));
    EXPECT_TRUE(near_colour(img.at(centre(3, 2)), never_filled_colour));
    // Row j = 0 is at the bottom of the picture.
    EXPECT_GT(centre(1, 0)[1], centre(1, 2)[1]);
    // Cells keep sharp edges: a quarter cell from the border still has the cell's colour.
    const Vec2d c = centre(2, 1);
    const double q = 0.2 * 0.5 * p.px_per_world;
    EXPECT_TRUE(near_colour(img.at({{c[0] + q, c[1] - q}}), grid.colours.map(12.0 / 30.0)));
    // The outline runs along the bottom edge.
    const Rgb edge = img.at(p.to_pixel({{2.0, 2.0}}));
    EXPECT_LT(std::max({edge.r, edge.g, edge.b}), 110);
}

TEST(PngSheet, FourPanelsSharedRangeAndHeading) {
    TempDir dir;
    std::vector<PlotFrame> frames;
    for (int k = 0; k < 4; ++k) {
        PlotFrame f;
        f.discs = {{0.5, 0.5, double(k)}};
        f.disc_radius = 0.2;
        f.outlines = {{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}, {{0, 0}}}};
        f.title = "t = " + std::to_string(5 * k) + " ms";
        f.value_label = "pressure [kPa]";
        frames.push_back(f);
    }
    PictureOptions options;
    options.width_px = 1000;
    options.heading = "die filling, four snapshots";
    write_sheet_png(dir / "s.png", frames, 2, options);
    const Image img(dir / "s.png");
    ASSERT_TRUE(img.ok());
    const PictureLayout layout = sheet_layout(frames, 2, options);
    EXPECT_EQ(img.width(), 1000);
    EXPECT_EQ(img.height(), layout.height_px);
    ASSERT_EQ(layout.panels.size(), 4u);
    const auto& pl = layout.panels;
    EXPECT_DOUBLE_EQ(pl[0].plot.y, pl[1].plot.y);
    EXPECT_DOUBLE_EQ(pl[2].plot.y, pl[3].plot.y);
    EXPECT_DOUBLE_EQ(pl[0].plot.x, pl[2].plot.x);
    EXPECT_GT(pl[1].plot.x, pl[0].plot.x + pl[0].plot.width);
    EXPECT_GT(pl[2].plot.y, pl[0].plot.y + pl[0].plot.height);
    EXPECT_LE(pl[3].plot.y + pl[3].plot.height, img.height());
    EXPECT_LE(pl[3].plot.x + pl[3].plot.width, layout.colour_bar.x);
    EXPECT_GT(img.height(), 2 * pl[0].plot.height);
    // The colour bar spans both rows.
    EXPECT_NEAR(layout.colour_bar.y, pl[0].plot.y, 1e-9);
    EXPECT_NEAR(layout.colour_bar.y + layout.colour_bar.height, pl[3].plot.y + pl[3].plot.height, 1e-9);

    EXPECT_LT(layout.range.min, 0.1);
    EXPECT_GT(layout.range.max, 2.9);
    for (int k = 0; k < 4; ++k)
        EXPECT_TRUE(near_colour(img.at(pl[k].to_pixel({{0.5, 0.5}})), frames[k].colours.map(fraction(layout.range, k))))
            << "panel " << k;
    int dark = 0;
    for (int y = 0; y < int(layout.heading_at[1]) + 2; ++y)
        for (int x = 0; x < img.width(); ++x) dark += img.at(x, y).g < 100;
    EXPECT_GT(dark, 50) << "heading";

    frames[2].vmax = 10.0;
    EXPECT_DOUBLE_EQ(sheet_layout(frames, 2, options).range.max, 10.0);
    EXPECT_EQ(sheet_layout(frames, 3, options).panels.size(), 4u);
}

TEST(PngErrors, UnwritablePathThrowsRunErrorNamingIt) {
    TempDir dir;
    const fs::path target = dir / "no-such-folder" / "f.png";
    const auto expect_run_error = [&](auto write) {
        try {
            write();
            FAIL() << "no exception";
        } catch (const RunError& e) {
            EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
        }
    };
    expect_run_error([&] { write_frame_png(target, one_disc_frame(), unit_box_options()); });
    expect_run_error([&] { write_sheet_png(target, {one_disc_frame()}, 2, unit_box_options()); });
    GridImage grid;
    grid.nx = grid.ny = 1;
    grid.cell = 1;
    grid.values = {0.5};
    expect_run_error([&] { write_grid_png(target, grid, {}); });
    EXPECT_TRUE(dir.names().empty());
}

TEST(PngErrors, InconsistentInputIsRejected) {
    PlotFrame frame = one_disc_frame();
    PictureOptions narrow;
    narrow.width_px = 50;
    EXPECT_THROW(frame_layout(frame, narrow), std::invalid_argument);
    EXPECT_THROW(sheet_layout({}, 2, {}), std::invalid_argument);
    EXPECT_THROW(sheet_layout({frame}, 0, {}), std::invalid_argument);
    frame.depth = {1.0, 2.0};
    EXPECT_THROW(frame_layout(frame, {}), std::invalid_argument);
    GridImage grid;
    grid.nx = 2;
    grid.ny = 2;
    grid.cell = 1;
    grid.values = {1, 2, 3};
    EXPECT_THROW(grid_layout(grid, {}), std::invalid_argument);
}

// A viewer polling the file while runs rewrite it sees either the old or the new picture.
TEST(PngAtomic, EarlierPictureIsReplacedOnlyWhole) {
    TempDir dir;
    PlotFrame a = one_disc_frame(), b = one_disc_frame();
    for (int i = 0; i < 2000; ++i) a.discs.push_back({0.0005 * i, 0.25, 0.0005 * i});
    b.title = "t = 9.00 ms   fill 40.0 %";
    const PictureOptions options = unit_box_options(800);
    write_frame_png(dir / "a.png", a, options);
    write_frame_png(dir / "b.png", b, options);
    const std::string bytes_a = read_bytes(dir / "a.png"), bytes_b = read_bytes(dir / "b.png");
    ASSERT_NE(bytes_a, bytes_b);
    fs::remove(dir / "a.png");
    fs::remove(dir / "b.png");

    const fs::path target = dir / "frame.png";
    write_frame_png(target, a, options);
    std::atomic<bool> done{false};
    int reads = 0, torn = 0;
    std::thread reader([&] {
        while (!done) {
            const std::string s = read_bytes(target);
            ++reads;
            torn += (s != bytes_a && s != bytes_b);
        }
    });
    for (int i = 0; i < 30; ++i) write_frame_png(target, i % 2 ? a : b, options);
    done = true;
    reader.join();
    EXPECT_GT(reads, 0);
    EXPECT_EQ(torn, 0) << "of " << reads << " reads";
    EXPECT_EQ(read_bytes(target), bytes_a);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"frame.png"});
}

TEST(PngProjection, ScreenAxesDepthAndBadViews) {
    const ScreenPoint front = project_orthographic(OrthoView{}, Vec3d{{1, 2, 3}});
    EXPECT_DOUBLE_EQ(front.x, 1);
    EXPECT_DOUBLE_EQ(front.y, 2);
    EXPECT_DOUBLE_EQ(front.depth, -3);  // looking down -z: larger z is nearer

    // Looking along +x with z up: screen right is -y.
    const OrthoView side{{{2, 0, 0}}, {{0, 0, 5}}};
    const std::vector<ScreenPoint> s = project_orthographic(side, {Vec3d{{4, 1, 2}}, Vec3d{{-1, 0, 0}}});
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(s[0].x, -1, 1e-12);
    EXPECT_NEAR(s[0].y, 2, 1e-12);
    EXPECT_NEAR(s[0].depth, 4, 1e-12);
    EXPECT_NEAR(s[1].depth, -1, 1e-12);

    const std::vector<Polyline> lines = project_polylines(side, {{Vec3d{{0, 0, 0}}, Vec3d{{0, 3, 1}}}});
    ASSERT_EQ(lines.size(), 1u);
    ASSERT_EQ(lines[0].size(), 2u);
    EXPECT_NEAR(lines[0][1][0], -3, 1e-12);
    EXPECT_NEAR(lines[0][1][1], 1, 1e-12);

    EXPECT_THROW(project_orthographic(OrthoView{{{0, 0, 0}}, {{0, 1, 0}}}, Vec3d{}), std::invalid_argument);
    EXPECT_THROW(project_orthographic(OrthoView{{{0, 0, -1}}, {{0, 0, 2}}}, Vec3d{}), std::invalid_argument);
}

TEST(PngProjection, ShadingFacesTheViewerAndNearIsBrighter) {
    const OrthoView view;
    EXPECT_DOUBLE_EQ(lambert_shade(view, {{0, 0, 3}}), 1.0);
    const double edge_on = lambert_shade(view, {{1, 0, 0}});
    EXPECT_GT(edge_on, 0.1);
    EXPECT_LT(edge_on, 0.5);
    EXPECT_DOUBLE_EQ(lambert_shade(view, {{0, 0, -1}}), edge_on);
    const double oblique = lambert_shade(view, {{1, 0, 1}});
    EXPECT_GT(oblique, edge_on);
    EXPECT_LT(oblique, 1.0);

    const std::vector<double> shade = depth_shade({2.0, 0.0, 1.0});
    EXPECT_DOUBLE_EQ(shade[1], 1.0);
    EXPECT_GT(shade[1], shade[2]);
    EXPECT_GT(shade[2], shade[0]);
    EXPECT_DOUBLE_EQ(shade[0], edge_on);
}

TEST(PngProjection, ProjectedParticlesRenderNearOverFar) {
    TempDir dir;
    const OrthoView view;  // down -z
    const std::vector<Vec3d> positions{Vec3d{{0.5, 0.5, 0.0}}, Vec3d{{0.5, 0.5, 1.0}}, Vec3d{{0.1, 0.1, -1.0}}};
    PlotFrame frame = projected_frame(view, positions, {0.0, 1.0, 0.5});
    ASSERT_EQ(frame.discs.size(), 3u);
    ASSERT_EQ(frame.depth.size(), 3u);
    ASSERT_EQ(frame.shade.size(), 3u);
    EXPECT_DOUBLE_EQ(frame.shade[1], 1.0);  // z = 1 is nearest
    frame.disc_radius = 0.05;
    frame.vmin = 0.0;
    frame.vmax = 1.0;
    frame.outlines = project_polylines(view, {{Vec3d{{0, 0, 0}}, Vec3d{{1, 0, 0}}, Vec3d{{1, 1, 0}}}});
    PictureOptions options;
    options.width_px = 600;
    write_frame_png(dir / "p.png", frame, options);
    const Image img(dir / "p.png");
    ASSERT_TRUE(img.ok());
    const PanelLayout p = frame_layout(frame, options).panels[0];
    EXPECT_TRUE(near_colour(img.at(p.to_pixel({{0.5, 0.5}})), frame.colours.map(1.0)));
    const Colour far = frame.colours.map(0.5);
    const double k = frame.shade[2];
    EXPECT_LT(k, 1.0);
    EXPECT_TRUE(near_colour(img.at(p.to_pixel({{0.1, 0.1}})), {k * far.r, k * far.g, k * far.b}));

    const std::vector<Vec3d> normals{Vec3d{{0, 0, 1}}, Vec3d{{1, 0, 0}}, Vec3d{{0, 0, 1}}};
    const PlotFrame lit = projected_frame(view, positions, {0.0, 1.0, 0.5}, normals);
    EXPECT_DOUBLE_EQ(lit.shade[0], 1.0);
    EXPECT_DOUBLE_EQ(lit.shade[1], lambert_shade(view, normals[1]));
    EXPECT_THROW(projected_frame(view, positions, {1.0}), std::invalid_argument);
}
