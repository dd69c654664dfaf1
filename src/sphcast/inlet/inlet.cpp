#include "sphcast/inlet/inlet.hpp"

#include <stdexcept>

namespace sphcast {

template <int D>
Inlet<D>::Inlet(InletShape<D> shape, ShotProfile profile, int virtual_rows, double rest_density)
    : shape_(std::move(shape)), profile_(std::move(profile)), virtual_rows_(virtual_rows), rest_density_(rest_density),
      mass_(double(real(rest_density * shape_.particle_volume()))) {  // as the particles store it, so sums are exact
    if (shape_.offsets.empty() || !(shape_.row_spacing > 0) || virtual_rows < 1)
        throw std::logic_error("Inlet: empty shape, zero row spacing or no virtual rows");
}

template <int D>
void Inlet<D>::place(ParticleSet<D>& p) {
    first_id_ = p.next_id;
    const double u = profile_.gate_velocity(0);
    // Row 0 (control) one row spacing upstream of the gate, virtual rows behind it.
    for (int row = 0; row <= virtual_rows_; ++row) {
        const Kind kind = row == 0 ? Kind::inlet_control : Kind::inlet_virtual;
        for (const auto& offset : shape_.offsets) {
            const Vec<D, double> x = shape_.centre + offset - shape_.normal * (double(row + 1) * shape_.row_spacing);
            home_.push_back(x);
            Vec<D> xr, vr;
            for (int a = 0; a < D; ++a) { xr[a] = real(x[a]); vr[a] = real(u * shape_.normal[a]); }
            p.add(kind, xr, vr, real(mass_), real(rest_density_));
        }
    }
}

template <int D>
void Inlet<D>::move_to_travel(ParticleSet<D>& p, double velocity) const {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = real(velocity * shape_.normal[a]);
    const std::ptrdiff_t n = std::ptrdiff_t(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (!is_inlet(p.kind[i])) continue;
        const Vec<D, double> x = home_[p.id[i] - first_id_] + shape_.normal * travel_;
        for (int a = 0; a < D; ++a) p.position[i][a] = real(x[a]);
        p.velocity[i] = p.velocity_half[i] = v;
    }
}

// The new fluid row takes the control particles' place and state (Sec. 4.1.2).
template <int D>
std::size_t Inlet<D>::spawn_row(ParticleSet<D>& p, double velocity) {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = real(velocity * shape_.normal[a]);
    const std::size_t n = p.size();
    std::size_t added = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (p.kind[i] != Kind::inlet_control) continue;
        const Vec<D, double> x = home_[p.id[i] - first_id_] + shape_.normal * travel_;
        Vec<D> xr;
        for (int a = 0; a < D; ++a) xr[a] = real(x[a]);
        const std::size_t k = p.add(Kind::fluid, xr, v, real(mass_), p.density[i]);
        p.pressure[k] = p.pressure[i];
        injected_kinetic_ += 0.5 * mass_ * double(dot(v, v));
        injected_moment_ += x * mass_;
        ++added;
    }
    spawned_ += added;
    return added;
}

template <int D>
std::size_t Inlet<D>::advance(ParticleSet<D>& p, double t, double dt) {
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

template <int D>
void Inlet<D>::save(BinaryWriter& out) const {
    out.vec(home_);
    out.pod(first_id_);
    out.pod(travel_);
    out.pod(std::uint64_t(spawned_));
    out.pod(injected_kinetic_);
    out.pod(injected_moment_);
}

template <int D>
void Inlet<D>::load(BinaryReader& in) {
    auto home = in.vec<Vec<D, double>>();
    if (home.size() != home_.size()) in.fail("an inlet of " + std::to_string(home.size()) + " particles, this case has " +
                                             std::to_string(home_.size()));
    home_ = std::move(home);
    first_id_ = in.pod<std::uint32_t>();
    travel_ = in.pod<double>();
    spawned_ = std::size_t(in.pod<std::uint64_t>());
    injected_kinetic_ = in.pod<double>();
    injected_moment_ = in.pod<Vec<D, double>>();
}

template class Inlet<2>;
template class Inlet<3>;

}  // namespace sphcast
