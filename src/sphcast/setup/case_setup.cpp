#include "sphcast/setup/case_setup.hpp"

#include <memory>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/cad.hpp"
#include "sphcast/geometry/dxf.hpp"
#include "sphcast/geometry/feature_edges.hpp"
#include "sphcast/geometry/inlet_patch.hpp"
#include "sphcast/setup/inlet_setup.hpp"
#include "sphcast/setup/memory_check.hpp"
#include "sphcast/setup/outline_walls.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/setup/surface_walls.hpp"
#include "sphcast/setup/wall_volumes.hpp"

namespace sphcast {
namespace {

// The die of a case: a 2D outline from a DXF drawing or a 3D surface mesh from a CAD file.
template <int D>
using Die = std::conditional_t<D == 2, Outline2D, SurfaceMesh>;

// Reads the die, refusing it before anything large is allocated when its particles would not
// fit in memory.
std::shared_ptr<const Outline2D> read_die2(const Case& c) {
    DxfOptions o;
    o.scale = c.geometry_file.scale;
    o.wall_layer = c.geometry_file.wall_layer;
    o.inlet_layer = c.geometry_file.inlet_layer;
    auto outline = std::make_shared<const Outline2D>(read_dxf_outline(c.geometry_file.file, o));
    check_fits_in_memory(estimate_particles(2, outline->area(), outline->perimeter(), c.spacing, die_wall_layer_count(c)),
                         c.spacing, 2, c.geometry_file.file);
    return outline;
}

std::shared_ptr<const SurfaceMesh> read_die3(const Case& c) {
    CadOptions o;
    o.scale = c.geometry_file.scale > 0 ? c.geometry_file.scale : 0.001;
    // A first mesh at the CAD kernel's own size gives volume and area, so that a die too
    // large for memory is refused before the fine mesh and the particles are made.
    const SurfaceMesh coarse = read_cad(c.geometry_file.file, o);
    check_fits_in_memory(estimate_particles(3, coarse.volume(), coarse.area(), c.spacing, die_wall_layer_count(c)),
                         c.spacing, 3, c.geometry_file.file);
    o.mesh_size = c.spacing;
    return std::make_shared<const SurfaceMesh>(read_cad(c.geometry_file.file, o));
}

template <int D>
std::shared_ptr<const Die<D>> read_die(const Case& c) {
    if constexpr (D == 2) return read_die2(c);
    else return read_die3(c);
}

template <int D>
Cavity<D> cavity_of(std::shared_ptr<const Die<D>> die) {
    Cavity<D> cav;
    if constexpr (D == 2) {
        const Bounds2D b = die->bounds();
        cav.min = b.lo;
        cav.max = b.hi;
        cav.outlines = die->walls;
        for (std::size_t i = 0; i < cav.outlines.size(); ++i)
            if (die->wall_closed[i]) cav.outlines[i].push_back(cav.outlines[i].front());
        cav.measure = die->area();
    } else {
        const Box3 b = die->bounds();
        cav.min = b.min;
        cav.max = b.max;
        cav.outlines = feature_edges(*die);
        cav.measure = die->volume();
    }
    cav.inside = [die](const Vec<D, double>& x) { return die->inside(x); };
    return cav;
}

// The gate: a drawing's inlet layer or the case's explicit segment (2D), a patch on the die
// surface (3D), checked against the die. The walls get a feeding duct behind a gate on the
// drawing's outline and behind any 3D patch, whose opening they leave free.
template <int D>
struct Gate {
    InletShape<D> shape;
    bool duct = false;
    std::optional<InletPatch3D> patch;
};

template <int D>
Gate<D> gate_of(const Case& c, const Die<D>& die) {
    Gate<D> g;
    if constexpr (D == 2) {
        g.duct = c.inlet.shape == "geometry";
        if (!g.duct) {
            g.shape = inlet_shape_of<2>(c);
            return g;
        }
        if (!die.inlet)
            throw InputError(c.geometry_file.file + ": inlet.shape is 'geometry' but the drawing has no inlet on layer '" +
                             c.geometry_file.inlet_layer + "'; draw the gate as a LINE on that layer or give "
                             "inlet.shape: segment with centre, normal and width");
        check_gate_width(die, c.spacing, c.geometry_file.file);
        g.shape = segment_inlet(die.inlet->centre, die.inlet->normal, die.inlet->width, c.spacing);
    } else {
        InletPatch3D patch;
        const InletSpec& in = c.inlet;
        patch.centre = Vec3d{{in.centre[0], in.centre[1], in.centre[2]}};
        patch.normal = Vec3d{{in.normal[0], in.normal[1], in.normal[2]}};
        patch.shape = in.shape == "circle" ? InletPatch3D::Shape::circle : InletPatch3D::Shape::rectangle;
        patch.width = in.width;
        patch.height = in.height;
        patch.radius = in.radius;
        patch.axis = Vec3d{{in.width_axis[0], in.width_axis[1], in.width_axis[2]}};
        check_inlet_patch(die, patch, c.spacing, c.geometry_file.file);
        g.duct = true;
        g.patch = patch;
        g.shape = inlet_shape_of<3>(c);
    }
    return g;
}

// Wall particles sit half a spacing further out than the paper's "on the wall", so that the
// fluid particles' own volumes (dp wide, centred half a spacing in from the drawn wall) tile
// the drawn cavity exactly: its area or volume and the gate are the drawing's. Their no-slip
// depth is measured from the drawn wall.
constexpr double wall_offset = 0.5;  // of dp

// A wall particle at x with inward normal n, depth behind the drawn wall.
template <int D>
void add_wall(Particles<D>& p, const Case& c, const Vec<D, double>& x, const Vec<D, double>& n, double depth, real mass) {
    Vec<D> xs, ns;
    for (int a = 0; a < D; ++a) { xs[a] = real(x[a]); ns[a] = real(n[a]); }
    add_wall_particle<D>(p, xs, mass, real(c.density), ns, real(depth));
}

// The die's walls, with a feeding duct of duct_length behind the gate (0: none). The outline
// walls of a drawing are placed on it and moved out along their normal; the surface walls of a
// mesh are placed at their depth, so that their spacing and the filling of their gaps hold
// where the particles end up (round a convex edge the layers spread apart).
template <int D>
void add_die_walls(Particles<D>& p, const Case& c, const Die<D>& die, const std::optional<Gate<D>>& gate, double duct_length) {
    const real mass = real(c.density * std::pow(c.spacing, D));
    const int rows = die_wall_layer_count(c);
    const std::size_t first = p.wall.size();
    const double offset = wall_offset * c.spacing;
    if constexpr (D == 2) {
        for (const WallParticle2& w : place_outline_walls(die, c.spacing, rows, duct_length))
            add_wall<2>(p, c, w.position - w.normal * offset, w.normal, w.depth + offset, mass);
    } else {
        SurfaceWallOptions o;
        o.spacing = c.spacing;
        o.rows = rows;
        if (gate) o.inlet = gate->patch;
        o.duct_length = duct_length;
        o.offset = offset;
        const WallPoints w = surface_wall_points(die, o);
        p.wall.reserve(first + w.size());
        for (std::size_t i = 0; i < w.size(); ++i) add_wall<3>(p, c, w.position[i], w.normal[i], w.depth[i], mass);
        equalise_wall_masses<3>(p.wall, first, p.wall.size(), c.spacing, c.density, CubicSplineKernel<3>(real(c.h())), rows);
    }
}

template <int D>
CaseSetup<D> setup_from_die(const Case& c, bool particles) {
    const std::shared_ptr<const Die<D>> die = read_die<D>(c);
    Setup<D> boxes = build_box_setup<D>(c, particles);
    CaseSetup<D> s{std::move(boxes.particles), boxes.domain, std::nullopt, cavity_of<D>(die)};
    std::optional<Gate<D>> gate;
    double duct = 0;
    if (c.inlet.active()) {
        gate = gate_of<D>(c, *die);
        const Inlet<D> probe(gate->shape, shot_profile_of(c, gate->shape.gate_measure), wall_layer_count(c), c.density);
        if (gate->duct) duct = probe.depth() + c.spacing;
    }
    if (particles) add_die_walls<D>(s.particles, c, *die, gate, duct);
    if (gate) {
        s.inlet = inlet_of<D>(c, std::move(gate->shape));
        if (particles) s.inlet->place(s.particles);
        s.cavity->gate_allowance = s.inlet->shape().normal * (0.5 * c.spacing);
    }
    return s;
}

}  // namespace

template <int D>
CaseSetup<D> build_case_setup(const Case& c, bool particles) {
    if (!c.geometry_file.file.empty()) return setup_from_die<D>(c, particles);
    Setup<D> boxes = build_box_setup<D>(c, particles);
    CaseSetup<D> s{std::move(boxes.particles), boxes.domain, std::nullopt, std::nullopt};
    if (c.inlet.active()) {
        s.inlet = inlet_of<D>(c, inlet_shape_of<D>(c));
        if (particles) s.inlet->place(s.particles);
    }
    return s;
}

template CaseSetup<2> build_case_setup<2>(const Case&, bool);
template CaseSetup<3> build_case_setup<3>(const Case&, bool);

}  // namespace sphcast
