#include "sphcast/pictures/picture_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sphcast {

namespace {

// Linear interpolation between order statistics; values is reordered.
double percentile(std::vector<double>& values, double p) {
    const double pos = p * double(values.size() - 1);
    const auto lo = std::size_t(pos);
    std::nth_element(values.begin(), values.begin() + lo, values.end());
    const double a = values[lo];
    if (lo + 1 >= values.size()) return a;
    const double b = *std::min_element(values.begin() + lo + 1, values.end());
    return a + (pos - double(lo)) * (b - a);
}

std::vector<double> disc_values(const PlotFrame& frame) {
    std::vector<double> v;
    v.reserve(frame.discs.size());
    for (const PlotDisc& d : frame.discs) v.push_back(d.value);
    return v;
}

void include(WorldBox& box, bool& any, double x, double y, double r) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    if (!any) box = {x - r, x + r, y - r, y + r};
    box = {std::min(box.xmin, x - r), std::max(box.xmax, x + r), std::min(box.ymin, y - r),
           std::max(box.ymax, y + r)};
    any = true;
}

void include_outlines(WorldBox& box, bool& any, const std::vector<Polyline>& outlines) {
    for (const Polyline& line : outlines)
        for (const Vec2d& p : line) include(box, any, p[0], p[1], 0);
}

WorldBox united(const WorldBox& a, const WorldBox& b) {
    return {std::min(a.xmin, b.xmin), std::max(a.xmax, b.xmax), std::min(a.ymin, b.ymin),
            std::max(a.ymax, b.ymax)};
}

// A zero extent (one point, one straight line) would make the scale infinite.
WorldBox non_degenerate(WorldBox box) {
    const double span = std::max({box.xmax - box.xmin, box.ymax - box.ymin, 0.0});
    const double least = span > 0 ? 0.01 * span : 0.5;
    if (box.xmax - box.xmin < least) {
        const double c = 0.5 * (box.xmin + box.xmax);
        box.xmin = c - 0.5 * least, box.xmax = c + 0.5 * least;
    }
    if (box.ymax - box.ymin < least) {
        const double c = 0.5 * (box.ymin + box.ymax);
        box.ymin = c - 0.5 * least, box.ymax = c + 0.5 * least;
    }
    return box;
}

WorldBox picture_box(const WorldBox& content, const PictureOptions& options) {
    if (options.world) return non_degenerate(*options.world);
    WorldBox box = non_degenerate(content);
    const double m = options.margin * std::max(box.xmax - box.xmin, box.ymax - box.ymin);
    return {box.xmin - m, box.xmax + m, box.ymin - m, box.ymax + m};
}

void check_options(const PictureOptions& options) {
    if (options.width_px < 200 || options.width_px > 16000)
        throw std::invalid_argument("picture width " + std::to_string(options.width_px) +
                                    " px is outside 200..16000");
}

void check_frame(const PlotFrame& frame) {
    const std::size_t n = frame.discs.size();
    if ((!frame.shade.empty() && frame.shade.size() != n) || (!frame.depth.empty() && frame.depth.size() != n))
        throw std::invalid_argument("plot frame: shade and depth need one entry per disc or none");
}

// Panels of equal size in a grid, one world box and scale for all, the colour bar on the
// right spanning the plot rows. Sizes scale with the font, which scales with the width.
PictureLayout panel_grid(int count, int columns, const WorldBox& world, const PictureOptions& options,
                         bool titles, bool heading) {
    PictureLayout out;
    const double width = options.width_px;
    const double fs = std::clamp(width / 64.0, 10.0, 48.0);
    const double pad = fs;
    const double bar_strip = 9.0 * fs;  // bar, ticks, tick labels and the rotated label
    const double heading_h = heading ? 2.4 * fs : 0.0;
    const double title_h = titles ? 1.8 * fs : 0.0;
    const int cols = std::min(columns, count);
    const int rows = (count + cols - 1) / cols;

    const double cell_w = (width - pad - bar_strip) / cols;
    const double avail_w = cell_w - pad;
    const double wx = world.xmax - world.xmin;
    const double wy = world.ymax - world.ymin;
    // Tall geometries are limited in height rather than producing endless pictures.
    const double scale = std::min(avail_w / wx, 1.4 * avail_w / wy);
    const double plot_w = wx * scale;
    const double plot_h = wy * scale;
    // Flat geometries still get a colour bar long enough to read.
    const double min_bar_h = 10.0 * fs;
    const double area_h = std::max(plot_h, (min_bar_h - (rows - 1) * (title_h + pad)) / rows);
    const double top = 0.5 * pad + heading_h;
    const double row_h = title_h + area_h + pad;

    out.width_px = options.width_px;
    out.height_px = int(std::ceil(top + rows * row_h));
    out.font_px = fs;
    out.heading_at = {{0.5 * pad, 0.5 * pad + 0.7 * heading_h}};
    for (int k = 0; k < count; ++k) {
        const double cell_x = 0.5 * pad + (k % cols) * cell_w;
        const double cell_y = top + (k / cols) * row_h;
        PanelLayout p;
        p.plot = {cell_x + 0.5 * pad + 0.5 * (avail_w - plot_w), cell_y + title_h + 0.5 * (area_h - plot_h),
                  plot_w, plot_h};
        p.title_at = {{cell_x + 0.5 * pad, cell_y + 0.72 * title_h}};
        p.world = world;
        p.px_per_world = scale;
        out.panels.push_back(p);
    }
    out.colour_bar = {0.5 * pad + cols * cell_w, top + title_h, 1.2 * fs, rows * area_h + (rows - 1) * (title_h + pad)};
    return out;
}

PictureLayout frames_layout(const std::vector<PlotFrame>& frames, int columns, const PictureOptions& options,
                            bool heading) {
    check_options(options);
    if (frames.empty()) throw std::invalid_argument("picture sheet: no frames");
    if (columns < 1) throw std::invalid_argument("picture sheet: columns must be at least 1");
    WorldBox content = content_box(frames.front());
    bool titles = false;
    for (const PlotFrame& f : frames) {
        check_frame(f);
        content = united(content, content_box(f));
        titles = titles || !f.title.empty();
    }
    PictureLayout out = panel_grid(int(frames.size()), columns, picture_box(content, options), options, titles, heading);
    out.range = sheet_range(frames);
    return out;
}

}  // namespace

ValueRange robust_range(std::vector<double> values, std::optional<double> vmin, std::optional<double> vmax) {
    std::erase_if(values, [](double v) { return !std::isfinite(v); });
    ValueRange r{vmin.value_or(0.0), vmax.value_or(1.0)};
    if (!values.empty()) {
        if (!vmin) r.min = percentile(values, 0.01);
        if (!vmax) r.max = percentile(values, 0.99);
    }
    if (r.max > r.min) return r;
    if (vmin && !vmax) return {r.min, r.min + std::max(1.0, std::abs(r.min))};
    if (vmax && !vmin) return {r.max - std::max(1.0, std::abs(r.max)), r.max};
    const double c = 0.5 * (r.min + r.max);
    const double half = std::max(0.5 * std::abs(c), 0.5);
    return {c - half, c + half};
}

ValueRange frame_range(const PlotFrame& frame) { return robust_range(disc_values(frame), frame.vmin, frame.vmax); }

ValueRange sheet_range(const std::vector<PlotFrame>& frames) {
    std::vector<double> pooled;
    std::optional<double> lo, hi;
    for (const PlotFrame& f : frames) {
        const std::vector<double> v = disc_values(f);
        pooled.insert(pooled.end(), v.begin(), v.end());
        if (f.vmin) lo = std::min(lo.value_or(*f.vmin), *f.vmin);
        if (f.vmax) hi = std::max(hi.value_or(*f.vmax), *f.vmax);
    }
    return robust_range(std::move(pooled), lo, hi);
}

ValueRange grid_range(const GridImage& grid) { return robust_range(grid.values, grid.vmin, grid.vmax); }

WorldBox content_box(const PlotFrame& frame) {
    WorldBox box;
    bool any = false;
    for (const PlotDisc& d : frame.discs) include(box, any, d.x, d.y, frame.disc_radius);
    const double wall_r = frame.wall_radius > 0 ? frame.wall_radius : frame.disc_radius;
    for (const Vec2d& w : frame.walls) include(box, any, w[0], w[1], wall_r);
    include_outlines(box, any, frame.outlines);
    return any ? box : WorldBox{0, 1, 0, 1};
}

WorldBox content_box(const GridImage& grid) {
    WorldBox box{grid.origin[0], grid.origin[0] + grid.nx * grid.cell, grid.origin[1],
                 grid.origin[1] + grid.ny * grid.cell};
    bool any = true;
    include_outlines(box, any, grid.outlines);
    return box;
}

Vec2d PanelLayout::to_pixel(const Vec2d& w) const {
    return {{plot.x + (w[0] - world.xmin) * px_per_world, plot.y + (world.ymax - w[1]) * px_per_world}};
}

PictureLayout frame_layout(const PlotFrame& frame, const PictureOptions& options) {
    return frames_layout({frame}, 1, options, false);
}

PictureLayout sheet_layout(const std::vector<PlotFrame>& frames, int columns, const PictureOptions& options) {
    return frames_layout(frames, columns, options, !options.heading.empty());
}

PictureLayout grid_layout(const GridImage& grid, const PictureOptions& options) {
    check_options(options);
    if (grid.nx < 1 || grid.ny < 1 || !(grid.cell > 0))
        throw std::invalid_argument("grid image: needs nx, ny >= 1 and a positive cell size");
    if (grid.values.size() != std::size_t(grid.nx) * std::size_t(grid.ny))
        throw std::invalid_argument("grid image: " + std::to_string(grid.values.size()) + " values for " +
                                    std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " cells");
    PictureLayout out = panel_grid(1, 1, picture_box(content_box(grid), options), options, !grid.title.empty(), false);
    out.range = grid_range(grid);
    return out;
}

}  // namespace sphcast
