#pragma once
// An in-memory cairo drawing surface for the PNG writers: owns the surface and context,
// offers the few primitives the pictures use and encodes the result as PNG bytes, so the
// file itself can be written atomically.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <cairo.h>

#include "sphcast/pictures/colour_map.hpp"
#include "sphcast/pictures/picture_layout.hpp"

namespace sphcast {

class CairoCanvas {
public:
    // White, opaque; throws RunError naming path when cairo cannot allocate the surface.
    CairoCanvas(int width_px, int height_px, const std::filesystem::path& path);

    cairo_t* context() const { return cr_.get(); }
    cairo_surface_t* surface() const { return surface_.get(); }

    void fill_disc(const Vec2d& centre, double radius_px, const Colour& colour);
    void stroke_polyline(const std::vector<Vec2d>& pixels, double width_px, const Colour& colour);
    void text(const Vec2d& baseline_start, const std::string& s, double size_px, bool bold = false);
    double text_width(const std::string& s, double size_px);
    void clip_to(const PixelRect& r);
    void reset_clip();

    // Throws RunError naming path when encoding fails.
    std::string png_bytes() const;

private:
    struct SurfaceFree {
        void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
    };
    struct ContextFree {
        void operator()(cairo_t* c) const { cairo_destroy(c); }
    };

    std::filesystem::path path_;  // only for error messages
    std::unique_ptr<cairo_surface_t, SurfaceFree> surface_;
    std::unique_ptr<cairo_t, ContextFree> cr_;
};

inline void set_colour(cairo_t* cr, const Colour& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

}  // namespace sphcast
