#include "sphcast/setup/inlet_setup.hpp"

#include <stdexcept>

#include "sphcast/setup/box_setup.hpp"

namespace sphcast {
namespace {

template <int D>
Vec<D, double> vec_of(const std::array<double, 3>& a) {
    Vec<D, double> v;
    for (int k = 0; k < D; ++k) v[k] = a[k];
    return v;
}

}  // namespace

template <int D>
InletShape<D> inlet_shape_of(const Case& c) {
    const InletSpec& in = c.inlet;
    const auto centre = vec_of<D>(in.centre), normal = vec_of<D>(in.normal);
    if constexpr (D == 2) {
        if (in.shape == "segment") return segment_inlet(centre, normal, in.width, c.spacing);
    } else {
        if (in.shape == "rectangle")
            return rectangle_inlet(centre, normal, vec_of<3>(in.width_axis), in.width, in.height, c.spacing);
        if (in.shape == "circle") return circle_inlet(centre, normal, in.radius, c.spacing);
    }
    throw std::logic_error("inlet_shape_of: inlet.shape '" + in.shape + "' has no explicit gate");
}

ShotProfile shot_profile_of(const Case& c, double gate_measure) {
    const InletSpec& in = c.inlet;
    if (in.profile_time.empty()) return ShotProfile::constant(in.velocity);
    const double gate_area = c.dimension == 2 ? gate_measure * c.geometry_file.thickness : gate_measure;
    const double scale = in.plunger_area > 0 ? in.plunger_area / gate_area : 1.0;
    return ShotProfile::table(in.profile_time, in.profile_velocity, scale);
}

template <int D>
std::optional<Inlet<D>> inlet_of(const Case& c, InletShape<D> shape) {
    if (!c.inlet.active()) return std::nullopt;
    const double gate = shape.gate_measure;
    return Inlet<D>(std::move(shape), shot_profile_of(c, gate), wall_layer_count(c), c.density);
}

template <int D>
std::optional<Inlet<D>> place_inlet(const Case& c, InletShape<D> shape, Particles<D>& p) {
    std::optional<Inlet<D>> inlet = inlet_of<D>(c, std::move(shape));
    if (inlet) inlet->place(p);
    return inlet;
}

template InletShape<2> inlet_shape_of<2>(const Case&);
template InletShape<3> inlet_shape_of<3>(const Case&);
template std::optional<Inlet<2>> inlet_of<2>(const Case&, InletShape<2>);
template std::optional<Inlet<3>> inlet_of<3>(const Case&, InletShape<3>);
template std::optional<Inlet<2>> place_inlet<2>(const Case&, InletShape<2>, Particles<2>&);
template std::optional<Inlet<3>> place_inlet<3>(const Case&, InletShape<3>, Particles<3>&);

}  // namespace sphcast
