#include "sphcast/pictures/cairo_canvas.hpp"

#include <numbers>

#include "sphcast/core/error.hpp"

namespace sphcast {

namespace {

[[noreturn]] void cairo_failed(const std::filesystem::path& path, const std::string& step, cairo_status_t status) {
    throw RunError("cannot write '" + path.string() + "': " + step + ": " + cairo_status_to_string(status));
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

CairoCanvas::CairoCanvas(int width_px, int height_px, const std::filesystem::path& path)
    : path_(path), surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px)) {
    if (cairo_status_t s = cairo_surface_status(surface_.get()); s != CAIRO_STATUS_SUCCESS)
        cairo_failed(path_, "creating a " + std::to_string(width_px) + " x " + std::to_string(height_px) + " image", s);
    cr_.reset(cairo_create(surface_.get()));
    if (cairo_status_t s = cairo_status(cr_.get()); s != CAIRO_STATUS_SUCCESS) cairo_failed(path_, "drawing", s);
    cairo_set_source_rgb(cr_.get(), 1, 1, 1);
    cairo_paint(cr_.get());
}

void CairoCanvas::fill_disc(const Vec2d& centre, double radius_px, const Colour& colour) {
    cairo_t* cr = cr_.get();
    cairo_new_path(cr);
    cairo_arc(cr, centre[0], centre[1], radius_px, 0, 2 * std::numbers::pi);
    set_colour(cr, colour);
    cairo_fill(cr);
}

void CairoCanvas::stroke_polyline(const std::vector<Vec2d>& pixels, double width_px, const Colour& colour) {
    if (pixels.size() < 2) return;
    cairo_t* cr = cr_.get();
    cairo_new_path(cr);
    cairo_move_to(cr, pixels[0][0], pixels[0][1]);
    for (std::size_t i = 1; i < pixels.size(); ++i) cairo_line_to(cr, pixels[i][0], pixels[i][1]);
    cairo_set_line_width(cr, width_px);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    set_colour(cr, colour);
    cairo_stroke(cr);
}

void CairoCanvas::text(const Vec2d& baseline_start, const std::string& s, double size_px, bool bold) {
    if (s.empty()) return;
    cairo_t* cr = cr_.get();
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size_px);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, baseline_start[0], baseline_start[1]);
    cairo_show_text(cr, s.c_str());
    cairo_new_path(cr);
}

double CairoCanvas::text_width(const std::string& s, double size_px) {
    cairo_t* cr = cr_.get();
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size_px);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    return e.x_advance;
}

void CairoCanvas::clip_to(const PixelRect& r) {
    cairo_reset_clip(cr_.get());
    cairo_new_path(cr_.get());
    cairo_rectangle(cr_.get(), r.x, r.y, r.width, r.height);
    cairo_clip(cr_.get());
}

void CairoCanvas::reset_clip() { cairo_reset_clip(cr_.get()); }

std::string CairoCanvas::png_bytes() const {
    cairo_surface_flush(surface_.get());
    std::string bytes;
    if (cairo_status_t s = cairo_surface_write_to_png_stream(surface_.get(), append_bytes, &bytes);
        s != CAIRO_STATUS_SUCCESS)
        cairo_failed(path_, "encoding PNG", s);
    return bytes;
}

}  // namespace sphcast
