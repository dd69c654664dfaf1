#include "sphcast/inlet/inlet.hpp"

#include <cstring>
#include <stdexcept>

#include "sphcast/exec/parallel_for.hpp"

namespace sphcast {

template <int D>
Inlet<D>::Inlet(InletShape<D> shape, ShotProfile profile, int virtual_rows, double rest_density)
    : shape_(std::move(shape)), profile_(std::move(profile)), virtual_rows_(virtual_rows), rest_density_(rest_density),
      mass_(double(real(rest_density * shape_.particle_volume()))) {  // as the particles store it, so sums are exact
    if (shape_.offsets.empty() || !(shape_.row_spacing > 0) || virtual_rows < 1)
        throw std::logic_error("Inlet: empty shape, zero row spacing or no virtual rows");
}

template <int D>
void Inlet<D>::place(Particles<D>& p) {
    first_id_ = p.next_id;
    const double u = profile_.gate_velocity(0);
    ParticleGroup& g = p.inlet;
    // Row 0 (control) one row spacing upstream of the gate, virtual rows behind it.
    for (int row = 0; row <= virtual_rows_; ++row) {
        const Kind kind = row == 0 ? Kind::inlet_control : Kind::inlet_virtual;
        for (const auto& offset : shape_.offsets) {
            const Vec<D, double> x = shape_.centre + offset - shape_.normal * (double(row + 1) * shape_.row_spacing);
            home_.push_back(x);
            Vec<D> xr, vr;
            for (int a = 0; a < D; ++a) { xr[a] = real(x[a]); vr[a] = real(u * shape_.normal[a]); }
            const std::size_t k = g.append();
            vector_field<D>(g, "position").set(k, xr);
            vector_field<D>(g, "velocity").set(k, vr);
            g.scalar("mass")[k] = real(mass_);
            g.scalar("density")[k] = real(rest_density_);
            g.scalar("control_row")[k] = kind == Kind::inlet_control ? 1.f : 0.f;
            integer_field<std::uint32_t>(g, "id")[k] = p.next_id++;
        }
    }
}

template <int D>
void Inlet<D>::move_to_travel(Particles<D>& p, double velocity) const {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = real(velocity * shape_.normal[a]);
    const VectorRef<D> x = vector_field<D>(p.inlet, "position"), vel = vector_field<D>(p.inlet, "velocity");
    const std::uint32_t* id = integer_field<std::uint32_t>(p.inlet, "id");
    for_each_particle(p.inlet.size(), [&](std::size_t i) {
        const Vec<D, double> at = home_[id[i] - first_id_] + shape_.normal * travel_;
        Vec<D> xr;
        for (int a = 0; a < D; ++a) xr[a] = real(at[a]);
        x.set(i, xr);
        vel.set(i, v);
    });
}

// The new fluid row takes the control particles' place and state (Sec. 4.1.2): every field
// the fluid and the inlet set both carry is copied, into the half-step copy of a state field
// too (so a field a model declares on both groups, a temperature say, enters with the melt).
template <int D>
std::size_t Inlet<D>::spawn_row(Particles<D>& p, double velocity) {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = real(velocity * shape_.normal[a]);
    ParticleGroup &in = p.inlet, &fluid = p.fluid;
    const float* control_row = in.scalar_data("control_row");
    const std::uint32_t* in_id = integer_field<std::uint32_t>(in, "id");
    std::vector<std::size_t> control;
    for (std::size_t i = 0; i < in.size(); ++i)
        if (control_row[i] > 0) control.push_back(i);
    const std::size_t first = fluid.append(control.size());
    for (FieldId f = 0; f < fluid.fields().size(); ++f) {
        const FieldSpec& spec = fluid.spec(f);
        if (spec.role == FieldRole::rate || spec.name == "id") continue;
        std::string from = spec.name;
        if (spec.role == FieldRole::half_step) from = from.substr(0, from.size() - 5);  // "_half"
        if (!in.has(from)) continue;
        const FieldId g = in.id(from);
        if (in.spec(g).components != spec.components || in.spec(g).type != spec.type) continue;
        for (int k = 0; k < spec.components; ++k)
            for (std::size_t n = 0; n < control.size(); ++n)
                std::memcpy(fluid.column(f, k).at(first + n), in.column(g, k).at(control[n]), fluid.column(f, k).element_bytes());
    }
    const VectorRef<D> x = vector_field<D>(fluid, "position"), vel = vector_field<D>(fluid, "velocity"), vel_half = vector_field<D>(fluid, "velocity_half");
    std::uint32_t* id = integer_field<std::uint32_t>(fluid, "id");
    for (std::size_t n = 0; n < control.size(); ++n) {
        const std::size_t k = first + n;
        const Vec<D, double> at = home_[in_id[control[n]] - first_id_] + shape_.normal * travel_;
        Vec<D> xr;
        for (int a = 0; a < D; ++a) xr[a] = real(at[a]);
        x.set(k, xr);
        vel.set(k, v);
        vel_half.set(k, v);
        id[k] = p.next_id++;
        injected_kinetic_ += 0.5 * mass_ * double(dot(v, v));
        injected_moment_ += at * mass_;
    }
    spawned_ += control.size();
    return control.size();
}

template <int D>
std::size_t Inlet<D>::advance(Particles<D>& p, double t, double dt) {
    travel_ += profile_.displacement(t, t + dt);
    const double u = profile_.gate_velocity(t + dt);
    std::size_t added = 0;
    while (travel_ >= shape_.row_spacing) {
        added += spawn_row(p, u);
        travel_ -= shape_.row_spacing;
    }
    move_to_travel(p, u);
    return added;
}

template class Inlet<2>;
template class Inlet<3>;

}  // namespace sphcast
