#include "sphcast/pictures/png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>

#include "sphcast/output/atomic_file.hpp"
#include "sphcast/pictures/cairo_canvas.hpp"

namespace sphcast {

namespace {

constexpr int colour_bar_stops = 64;

double fraction(const ValueRange& r, double v) { return (v - r.min) / (r.max - r.min); }

Colour scaled(const Colour& c, double f) {
    const double k = std::clamp(std::isnan(f) ? 1.0 : f, 0.0, 1.0);
    return {c.r * k, c.g * k, c.b * k};
}

// Far to near when depths are given (NaN counts as farthest), else as listed.
std::vector<std::size_t> drawing_order(const PlotFrame& frame) {
    std::vector<std::size_t> order(frame.discs.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (frame.depth.empty()) return order;
    const auto key = [&](std::size_t i) {
        const double d = frame.depth[i];
        return std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) > key(b); });
    return order;
}

// Lines a little thicker on larger pictures, never thinner than a pixel.
double line_width(const PictureLayout& layout) { return std::max(1.0, layout.font_px / 9.0); }

// Radii below a pixel would vanish under antialiasing.
double pixel_radius(double world_radius, const PanelLayout& panel) {
    return std::max(0.75, world_radius * panel.px_per_world);
}

void draw_outlines(CairoCanvas& canvas, const std::vector<Polyline>& outlines, const PanelLayout& panel,
                   double width_px) {
    for (const Polyline& line : outlines) {
        std::vector<Vec2d> pixels;
        pixels.reserve(line.size());
        for (const Vec2d& p : line) pixels.push_back(panel.to_pixel(p));
        canvas.stroke_polyline(pixels, width_px, outline_colour);
    }
}

void draw_frame(CairoCanvas& canvas, const PlotFrame& frame, const PanelLayout& panel, const PictureLayout& layout,
                const ColourMap& colours) {
    canvas.clip_to(panel.plot);
    const double wall_r = pixel_radius(frame.wall_radius > 0 ? frame.wall_radius : frame.disc_radius, panel);
    for (const Vec2d& w : frame.walls) canvas.fill_disc(panel.to_pixel(w), wall_r, wall_colour);
    const double disc_r = pixel_radius(frame.disc_radius, panel);
    for (std::size_t i : drawing_order(frame)) {
        const PlotDisc& d = frame.discs[i];
        const Colour c = colours.map(fraction(layout.range, d.value));
        canvas.fill_disc(panel.to_pixel({{d.x, d.y}}), disc_r, frame.shade.empty() ? c : scaled(c, frame.shade[i]));
    }
    draw_outlines(canvas, frame.outlines, panel, line_width(layout));
    canvas.reset_clip();
    canvas.text(panel.title_at, frame.title, layout.font_px);
}

// Round steps of 1, 2 or 5 times a power of ten, about five of them across the range.
std::vector<double> nice_ticks(const ValueRange& r) {
    const double raw = (r.max - r.min) / 5.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double n = raw / mag;
    const double step = (n < 1.5 ? 1.0 : n < 3.5 ? 2.0 : n < 7.5 ? 5.0 : 10.0) * mag;
    std::vector<double> ticks;
    const double first = std::ceil(r.min / step - 1e-9);
    for (double k = first; k * step <= r.max + 1e-9 * step; k += 1.0)
        ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);  // an exact 0, never "-0" or "1e-17"
    return ticks;
}

std::string tick_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

// Returns the width of the widest tick label, for placing the bar's label beside them.
double draw_bar_ticks(CairoCanvas& canvas, const PictureLayout& layout) {
    const PixelRect& bar = layout.colour_bar;
    const double fs = layout.font_px;
    cairo_t* cr = canvas.context();
    double widest_label = 0;
    for (double v : nice_ticks(layout.range)) {
        const double y = bar.y + bar.height * (1.0 - fraction(layout.range, v));
        cairo_move_to(cr, bar.x + bar.width, y);
        cairo_line_to(cr, bar.x + bar.width + 0.4 * fs, y);
        set_colour(cr, outline_colour);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        const std::string label = tick_text(v);
        canvas.text({{bar.x + bar.width + 0.6 * fs, y + 0.35 * fs}}, label, fs);
        widest_label = std::max(widest_label, canvas.text_width(label, fs));
    }
    return widest_label;
}

void draw_colour_bar(CairoCanvas& canvas, const PictureLayout& layout, const ColourMap& colours,
                     const std::string& label) {
    const PixelRect& bar = layout.colour_bar;
    cairo_t* cr = canvas.context();
    cairo_pattern_t* gradient = cairo_pattern_create_linear(0, bar.y + bar.height, 0, bar.y);
    for (int i = 0; i <= colour_bar_stops; ++i) {
        const double t = double(i) / colour_bar_stops;
        const Colour c = colours.map(t);
        cairo_pattern_add_color_stop_rgb(gradient, t, c.r, c.g, c.b);
    }
    cairo_rectangle(cr, bar.x, bar.y, bar.width, bar.height);
    cairo_set_source(cr, gradient);
    cairo_fill(cr);
    cairo_pattern_destroy(gradient);
    cairo_rectangle(cr, bar.x, bar.y, bar.width, bar.height);
    set_colour(cr, outline_colour);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);

    const double widest = draw_bar_ticks(canvas, layout);
    if (label.empty()) return;
    // Read bottom to top, centred on the bar, right of the tick labels.
    const double fs = layout.font_px;
    cairo_save(cr);
    cairo_translate(cr, bar.x + bar.width + 1.0 * fs + widest + 1.1 * fs,
                    bar.y + 0.5 * (bar.height + canvas.text_width(label, fs)));
    cairo_rotate(cr, -0.5 * std::numbers::pi);
    canvas.text({{0, 0}}, label, fs);
    cairo_restore(cr);
}

std::uint32_t pixel_rgb(const Colour& c) {
    const auto channel = [](double v) { return std::uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return channel(c.r) << 16 | channel(c.g) << 8 | channel(c.b);
}

Colour cell_colour(const GridImage& grid, const ValueRange& range, double v) {
    if (std::isnan(v)) return {1, 1, 1};
    if (!std::isfinite(v)) return never_filled_colour;
    return grid.colours.map(fraction(range, v));
}

// One image pixel per cell, scaled up without smoothing so cells keep sharp edges.
void draw_cells(CairoCanvas& canvas, const GridImage& grid, const PanelLayout& panel, const ValueRange& range,
                const std::filesystem::path& path) {
    CairoCanvas cells(grid.nx, grid.ny, path);
    cairo_surface_t* image = cells.surface();
    cairo_surface_flush(image);
    unsigned char* data = cairo_image_surface_get_data(image);
    const int stride = cairo_image_surface_get_stride(image);
    for (int j = 0; j < grid.ny; ++j) {
        auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(grid.ny - 1 - j) * stride);
        for (int i = 0; i < grid.nx; ++i)
            row[i] = pixel_rgb(cell_colour(grid, range, grid.values[std::size_t(j) * grid.nx + i]));
    }
    cairo_surface_mark_dirty(image);

    cairo_t* cr = canvas.context();
    canvas.clip_to(panel.plot);
    cairo_save(cr);
    const Vec2d top_left = panel.to_pixel({{grid.origin[0], grid.origin[1] + grid.ny * grid.cell}});
    cairo_translate(cr, top_left[0], top_left[1]);
    const double px_per_cell = grid.cell * panel.px_per_world;
    cairo_scale(cr, px_per_cell, px_per_cell);
    cairo_set_source_surface(cr, image, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_rectangle(cr, 0, 0, grid.nx, grid.ny);
    cairo_fill(cr);
    cairo_restore(cr);
    canvas.reset_clip();
}

}  // namespace

void write_frame_png(const std::filesystem::path& path, const PlotFrame& frame, const PictureOptions& options) {
    const PictureLayout layout = frame_layout(frame, options);
    CairoCanvas canvas(layout.width_px, layout.height_px, path);
    draw_frame(canvas, frame, layout.panels.front(), layout, frame.colours);
    draw_colour_bar(canvas, layout, frame.colours, frame.value_label);
    write_file_atomic(path, canvas.png_bytes());
}

void write_sheet_png(const std::filesystem::path& path, const std::vector<PlotFrame>& frames, int columns,
                     const PictureOptions& options) {
    const PictureLayout layout = sheet_layout(frames, columns, options);
    CairoCanvas canvas(layout.width_px, layout.height_px, path);
    const ColourMap& colours = frames.front().colours;
    for (std::size_t k = 0; k < frames.size(); ++k) draw_frame(canvas, frames[k], layout.panels[k], layout, colours);
    draw_colour_bar(canvas, layout, colours, frames.front().value_label);
    canvas.text(layout.heading_at, options.heading, 1.25 * layout.font_px, true);
    write_file_atomic(path, canvas.png_bytes());
}

void write_grid_png(const std::filesystem::path& path, const GridImage& grid, const PictureOptions& options) {
    const PictureLayout layout = grid_layout(grid, options);
    const PanelLayout& panel = layout.panels.front();
    CairoCanvas canvas(layout.width_px, layout.height_px, path);
    draw_cells(canvas, grid, panel, layout.range, path);
    canvas.clip_to(panel.plot);
    draw_outlines(canvas, grid.outlines, panel, line_width(layout));
    canvas.reset_clip();
    canvas.text(panel.title_at, grid.title, layout.font_px);
    draw_colour_bar(canvas, layout, grid.colours, grid.value_label);
    write_file_atomic(path, canvas.png_bytes());
}

}  // namespace sphcast
