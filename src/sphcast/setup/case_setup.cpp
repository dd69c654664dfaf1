#include "sphcast/setup/case_setup.hpp"

#include <memory>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/dxf.hpp"
#include "sphcast/setup/inlet_setup.hpp"
#include "sphcast/setup/outline_walls.hpp"

namespace sphcast {
namespace {

DxfOptions dxf_options_of(const Case& c) {
    DxfOptions o;
    o.scale = c.geometry_file.scale;
    o.wall_layer = c.geometry_file.wall_layer;
    o.inlet_layer = c.geometry_file.inlet_layer;
    return o;
}

Cavity<2> cavity_of(std::shared_ptr<const Outline2D> outline) {
    Cavity<2> cav;
    const Bounds2D b = outline->bounds();
    cav.min = b.lo;
    cav.max = b.hi;
    cav.outlines = outline->walls;
    for (std::size_t i = 0; i < cav.outlines.size(); ++i)
        if (outline->wall_closed[i]) cav.outlines[i].push_back(cav.outlines[i].front());
    cav.measure = outline->area();
    cav.inside = [outline](const Vec<2, double>& x) { return outline->inside(x); };
    return cav;
}

// The gate of a drawing's inlet layer, or the case's explicit segment.
InletShape<2> gate_of(const Case& c, const Outline2D* outline) {
    if (c.inlet.shape != "geometry") return inlet_shape_of<2>(c);
    if (!outline->inlet)
        throw InputError(c.geometry_file.file + ": inlet.shape is 'geometry' but the drawing has no inlet on layer '" +
                         c.geometry_file.inlet_layer + "'; draw the gate as a LINE on that layer or give "
                         "inlet.shape: segment with centre, normal and width");
    return segment_inlet(outline->inlet->centre, outline->inlet->normal, outline->inlet->width, c.spacing);
}

// Walls of a 2D drawing: the outline's rows sit half a spacing further out than the paper's
// "on the wall", so that the fluid particles' own volumes (dp wide, centred half a spacing
// in from the drawn wall) tile the drawn cavity exactly: its area and the gate width are
// the drawing's. Their no-slip depth is measured from the drawn wall.
void add_outline_walls(ParticleSet<2>& p, const Case& c, const Outline2D& outline, double duct_length) {
    const real mass = real(c.density * c.spacing * c.spacing);
    for (const WallParticle2& w : place_outline_walls(outline, c.spacing, wall_layer_count(c), duct_length)) {
        const Vec2d x = w.position - w.normal * (0.5 * c.spacing);
        p.add(Kind::wall, Vec<2>{{real(x[0]), real(x[1])}}, Vec<2>{}, mass, real(c.density),
              Vec<2>{{real(w.normal[0]), real(w.normal[1])}}, real(w.depth + 0.5 * c.spacing));
    }
}

template <int D>
CaseSetup<D> setup_from_boxes(const Case& c) {
    Setup<D> boxes = build_box_setup<D>(c);
    CaseSetup<D> s{std::move(boxes.particles), boxes.domain, std::nullopt, std::nullopt};
    if (c.inlet.active()) s.inlet = place_inlet<D>(c, inlet_shape_of<D>(c), s.particles);
    return s;
}

CaseSetup<2> setup_from_drawing(const Case& c) {
    auto outline = std::make_shared<const Outline2D>(read_dxf_outline(c.geometry_file.file, dxf_options_of(c)));
    Setup<2> boxes = build_box_setup<2>(c);
    CaseSetup<2> s{std::move(boxes.particles), boxes.domain, std::nullopt, cavity_of(outline)};
    if (c.inlet.active()) {
        if (c.inlet.shape == "geometry") check_gate_width(*outline, c.spacing, c.geometry_file.file);
        InletShape<2> gate = gate_of(c, outline.get());
        const Inlet<2> probe(gate, shot_profile_of(c, gate.gate_measure), wall_layer_count(c), c.density);
        add_outline_walls(s.particles, c, *outline, c.inlet.shape == "geometry" ? probe.depth() + c.spacing : 0.0);
        s.inlet = place_inlet<2>(c, std::move(gate), s.particles);
    } else {
        add_outline_walls(s.particles, c, *outline, 0.0);
    }
    return s;
}

}  // namespace

template <int D>
CaseSetup<D> build_case_setup(const Case& c) {
    if (c.geometry_file.file.empty()) return setup_from_boxes<D>(c);
    if constexpr (D == 2) return setup_from_drawing(c);
    else throw InputError(c.geometry_file.file + ": 3D die drawings are not read yet");
}

template CaseSetup<2> build_case_setup<2>(const Case&);
template CaseSetup<3> build_case_setup<3>(const Case&);

}  // namespace sphcast
