#include "sphcast/setup/case_setup.hpp"

#include <memory>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/dxf.hpp"
#include "sphcast/geometry/feature_edges.hpp"
#include "sphcast/geometry/inlet_patch.hpp"
#include "sphcast/setup/surface_walls.hpp"
#include "sphcast/setup/wall_volumes.hpp"
#include "sphcast/setup/inlet_setup.hpp"
#include "sphcast/setup/memory_check.hpp"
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

// A wall particle placed from the drawn surface (x on it or behind it, inward normal n, depth
// behind it) sits half a spacing further out than the paper's "on the wall", so that the
// fluid particles' own volumes (dp wide, centred half a spacing in from the drawn wall) tile
// the drawn cavity exactly: its area or volume and the gate are the drawing's. Its no-slip
// depth is measured from the drawn wall.
template <int D>
void add_wall_behind_the_drawing(ParticleSet<D>& p, const Case& c, const Vec<D, double>& x, const Vec<D, double>& n,
                                 double depth, real mass) {
    const Vec<D, double> shifted = x - n * (0.5 * c.spacing);
    Vec<D> xs, ns;
    for (int a = 0; a < D; ++a) { xs[a] = real(shifted[a]); ns[a] = real(n[a]); }
    p.add(Kind::wall, xs, Vec<D>{}, mass, real(c.density), ns, real(depth + 0.5 * c.spacing));
}

void add_outline_walls(ParticleSet<2>& p, const Case& c, const Outline2D& outline, double duct_length) {
    const real mass = real(c.density * c.spacing * c.spacing);
    for (const WallParticle2& w : place_outline_walls(outline, c.spacing, wall_layer_count(c), duct_length))
        add_wall_behind_the_drawing<2>(p, c, w.position, w.normal, w.depth, mass);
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
    check_fits_in_memory(estimate_particles(2, outline->area(), outline->perimeter(), c.spacing, wall_layer_count(c)),
                         c.spacing, 2, c.geometry_file.file);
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

InletPatch3D patch_of(const Case& c) {
    InletPatch3D patch;
    const InletSpec& in = c.inlet;
    patch.centre = Vec3d{{in.centre[0], in.centre[1], in.centre[2]}};
    patch.normal = Vec3d{{in.normal[0], in.normal[1], in.normal[2]}};
    patch.shape = in.shape == "circle" ? InletPatch3D::Shape::circle : InletPatch3D::Shape::rectangle;
    patch.width = in.width;
    patch.height = in.height;
    patch.radius = in.radius;
    patch.axis = Vec3d{{in.width_axis[0], in.width_axis[1], in.width_axis[2]}};
    return patch;
}

Cavity<3> cavity_of(std::shared_ptr<const SurfaceMesh> mesh) {
    Cavity<3> cav;
    const Box3 b = mesh->bounds();
    cav.min = b.min;
    cav.max = b.max;
    cav.outlines = feature_edges(*mesh);
    cav.measure = mesh->volume();
    cav.inside = [mesh](const Vec<3, double>& x) { return mesh->inside(x); };
    return cav;
}

void add_surface_walls(ParticleSet<3>& p, const Case& c, const WallPoints& w) {
    const real mass = real(c.density * c.spacing * c.spacing * c.spacing);
    const std::size_t first = p.size();
    for (std::size_t i = 0; i < w.size(); ++i) add_wall_behind_the_drawing<3>(p, c, w.position[i], w.normal[i], w.depth[i], mass);
    equalise_wall_masses(p, first, p.size(), c.spacing, c.density, CubicSplineKernel<3>(real(c.h())), wall_layer_count(c));
}

CaseSetup<3> setup_from_cad(const Case& c) {
    CadOptions o;
    o.scale = c.geometry_file.scale > 0 ? c.geometry_file.scale : 0.001;
    // A first mesh at the CAD kernel's own size gives volume and area, so that a die too
    // large for memory is refused before the fine mesh and the particles are made.
    const SurfaceMesh coarse = read_cad(c.geometry_file.file, o);
    check_fits_in_memory(estimate_particles(3, coarse.volume(), coarse.area(), c.spacing, wall_layer_count(c)),
                         c.spacing, 3, c.geometry_file.file);
    o.mesh_size = c.spacing;
    auto mesh = std::make_shared<const SurfaceMesh>(read_cad(c.geometry_file.file, o));
    Setup<3> boxes = build_box_setup<3>(c);
    CaseSetup<3> s{std::move(boxes.particles), boxes.domain, std::nullopt, cavity_of(mesh)};
    SurfaceWallOptions w;
    w.spacing = c.spacing;
    w.rows = wall_layer_count(c);
    if (c.inlet.active()) {
        const InletPatch3D patch = patch_of(c);
        check_inlet_patch(*mesh, patch, c.spacing, c.geometry_file.file);
        InletShape<3> gate = inlet_shape_of<3>(c);
        const Inlet<3> probe(gate, shot_profile_of(c, gate.gate_measure), wall_layer_count(c), c.density);
        w.inlet = patch;
        w.duct_length = probe.depth() + c.spacing;
        add_surface_walls(s.particles, c, surface_wall_points(*mesh, w));
        s.inlet = place_inlet<3>(c, std::move(gate), s.particles);
    } else {
        add_surface_walls(s.particles, c, surface_wall_points(*mesh, w));
    }
    return s;
}

}  // namespace

template <int D>
CaseSetup<D> build_case_setup(const Case& c) {
    if (c.geometry_file.file.empty()) return setup_from_boxes<D>(c);
    CaseSetup<D> s = [&] {
        if constexpr (D == 2) return setup_from_drawing(c);
        else return setup_from_cad(c);
    }();
    if (s.inlet) s.cavity->gate_allowance = s.inlet->shape().normal * (0.5 * c.spacing);
    return s;
}

template CaseSetup<2> build_case_setup<2>(const Case&);
template CaseSetup<3> build_case_setup<3>(const Case&);

}  // namespace sphcast
