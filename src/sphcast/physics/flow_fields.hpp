#pragma once
// The particle fields of the weakly compressible flow (Eqs. 5-21), declared once per group,
// and FlowView: one group's fields as the terms read and write them. A group that lacks a
// field (walls have no density rate) leaves that reference empty.
#include <cstdint>

#include "sphcast/core/particles.hpp"
#include "sphcast/exec/parallel_for.hpp"

namespace sphcast {

// What decides which fields exist: resolved once from the case.
struct FlowFieldOptions {
    bool viscous = true;  // strain rates for the viscous term of Eq. 6
    bool xsph = true;     // the XSPH velocity of Eq. 21
    bool no_slip = true;  // walls carry an extrapolated velocity and strain rate
    bool shifting = false;  // the melt's shifting velocity (physics/particle_shifting.hpp)
};

template <int D>
void declare_flow_fields(Particles<D>& p, const FlowFieldOptions& o) {
    const auto vec = D;
    const int tensor = sym_size<D>;
    auto common = [&](ParticleGroup& g, FieldRole motion) {
        g.declare({"position", FieldType::f32, vec, motion, true, ""});
        g.declare({"mass", FieldType::f32, 1, FieldRole::property, true, ""});
        g.declare({"id", FieldType::u32, 1, FieldRole::property, true, ""});
        g.declare({"pressure", FieldType::f32, 1, FieldRole::derived, true, ""});
    };
    // The melt: leapfrog state (Eqs. 10-12) of velocity and density, moved by its velocity.
    common(p.fluid, FieldRole::state);
    p.fluid.declare_integrated("velocity", vec, "acceleration", true);
    p.fluid.declare_integrated("density", 1, "density_rate", true);
    if (o.xsph) p.fluid.declare({"xsph_velocity", FieldType::f32, vec, FieldRole::derived, false, ""});
    if (o.viscous) p.fluid.declare({"strain_rate", FieldType::f32, tensor, FieldRole::derived, false, ""});
    if (o.shifting) {
        p.fluid.declare({"shifting_velocity", FieldType::f32, vec, FieldRole::derived, false, ""});
        p.fluid.declare({"position_divergence", FieldType::f32, 1, FieldRole::derived, false, ""});
    }
    // The inlet set: placed and moved by the inlet; its density and pressure are the fluid's
    // extrapolated to it (physics/wall_pressure.hpp) and pass to the fluid rows it spawns.
    common(p.inlet, FieldRole::state);
    p.inlet.declare({"velocity", FieldType::f32, vec, FieldRole::state, true, ""});
    p.inlet.declare({"density", FieldType::f32, 1, FieldRole::property, true, ""});
    // 1 on the control row, which also pushes with Eq. 9 and becomes the next fluid row; 0 on
    // the virtual rows behind it.
    p.inlet.declare({"control_row", FieldType::f32, 1, FieldRole::property, false, ""});
    if (o.viscous) p.inlet.declare({"strain_rate", FieldType::f32, tensor, FieldRole::derived, false, ""});
    // The walls: at rest; the no-slip velocity is a field extrapolated from the fluid.
    common(p.wall, FieldRole::property);
    p.wall.declare({"velocity", FieldType::f32, vec, FieldRole::derived, true, ""});
    p.wall.declare({"density", FieldType::f32, 1, FieldRole::property, true, ""});
    p.wall.declare({"wall_normal", FieldType::f32, vec, FieldRole::property, false, ""});
    p.wall.declare({"wall_depth", FieldType::f32, 1, FieldRole::property, false, ""});
    if (o.no_slip) p.wall.declare({"sees_fluid", FieldType::f32, 1, FieldRole::derived, false, ""});
    if (o.no_slip && o.viscous) p.wall.declare({"strain_rate", FieldType::f32, tensor, FieldRole::derived, false, ""});
}

// The source fields a term reads of its neighbours, as bits: the loop layer copies exactly
// these of each neighbour into its staging buffers (exec/loops.hpp).
enum FlowRead : unsigned {
    reads_velocity = 1u << 0,
    reads_density = 1u << 1,
    reads_pressure = 1u << 2,
    reads_mass = 1u << 3,
    reads_strain_rate = 1u << 4,
    reads_wall_depth = 1u << 5,
    reads_sees_fluid = 1u << 6,
    reads_control_row = 1u << 7,
    reads_viscosity = 1u << 8,
    reads_position_divergence = 1u << 9,
    reads_shifting_velocity = 1u << 10,
};

template <int D>
struct FlowView {
    std::size_t size = 0;
    const std::uint8_t* halo = nullptr;  // ghost copies of other processes' particles (a distributed run)
    const std::uint8_t* edge = nullptr;  // owned particles that read ghosts (a distributed run)
    VectorRef<D> position, velocity;
    ScalarRef density, pressure, mass;
    TensorRef<D> strain_rate;
    // fluid only
    VectorRef<D> acceleration, xsph_velocity, shifting_velocity;
    ScalarRef density_rate, position_divergence;
    ScalarRef viscosity;  // with heat transfer: each particle's (physics/mushy_viscosity.hpp)
    // walls only
    VectorRef<D> wall_normal;
    ScalarRef wall_depth, sees_fluid;
    // inlet only
    ScalarRef control_row;

    // Calls f(column) for each float column that `reads` names, in a fixed order; f takes the
    // column pointer by reference (to read it, or to point it at a staged copy). The loop
    // layer stages exactly these columns of each neighbour (exec/loops.hpp).
    template <class Self, class F>
    static void columns_of(Self& v, unsigned reads, F&& f) {
        if (reads & reads_velocity) for (int a = 0; a < D; ++a) f(v.velocity.c[a]);
        if (reads & reads_density) f(v.density.v);
        if (reads & reads_pressure) f(v.pressure.v);
        if (reads & reads_mass) f(v.mass.v);
        if (reads & reads_strain_rate) for (int k = 0; k < sym_size<D>; ++k) f(v.strain_rate.c[k]);
        if (reads & reads_wall_depth) f(v.wall_depth.v);
        if (reads & reads_sees_fluid) f(v.sees_fluid.v);
        if (reads & reads_control_row) f(v.control_row.v);
        if (reads & reads_viscosity) f(v.viscosity.v);
        if (reads & reads_position_divergence) f(v.position_divergence.v);
        if (reads & reads_shifting_velocity) for (int a = 0; a < D; ++a) f(v.shifting_velocity.c[a]);
    }
    // The particles this process computes.
    Targets targets() const { return {size, halo}; }
    template <class F> void for_each_column(unsigned reads, F&& f) { columns_of(*this, reads, f); }
    template <class F> void for_each_column(unsigned reads, F&& f) const { columns_of(*this, reads, f); }
    static constexpr int columns(unsigned reads) {
        int n = 0;
        if (reads & reads_velocity) n += D;
        if (reads & reads_shifting_velocity) n += D;
        if (reads & reads_strain_rate) n += sym_size<D>;
        for (unsigned bit : {reads_density, reads_pressure, reads_mass, reads_wall_depth, reads_sees_fluid, reads_control_row,
                             reads_viscosity, reads_position_divergence})
            n += (reads & bit) ? 1 : 0;
        return n;
    }
};

template <int D>
FlowView<D> flow_view(ParticleGroup& g) {
    FlowView<D> v;
    v.size = g.size();
    auto vec = [&](const char* name, VectorRef<D>& r) { if (g.has(name)) r = vector_field<D>(g, name); };
    auto sca = [&](const char* name, ScalarRef& r) { if (g.has(name)) r = g.scalar(name); };
    vec("position", v.position);
    vec("velocity", v.velocity);
    sca("density", v.density);
    sca("pressure", v.pressure);
    sca("mass", v.mass);
    if (g.has("strain_rate")) v.strain_rate = tensor_field<D>(g, "strain_rate");
    vec("acceleration", v.acceleration);
    vec("xsph_velocity", v.xsph_velocity);
    vec("shifting_velocity", v.shifting_velocity);
    sca("density_rate", v.density_rate);
    sca("position_divergence", v.position_divergence);
    vec("wall_normal", v.wall_normal);
    sca("wall_depth", v.wall_depth);
    sca("sees_fluid", v.sees_fluid);
    sca("control_row", v.control_row);
    sca("viscosity", v.viscosity);
    v.halo = halo_markers(g);
    v.edge = edge_markers(g);
    return v;
}

}  // namespace sphcast
