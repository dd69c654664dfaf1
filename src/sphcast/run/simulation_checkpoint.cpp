// Simulation::save and load: what a checkpoint holds of the solver.
#include "sphcast/particles/particle_io.hpp"
#include "sphcast/run/simulation.hpp"

namespace sphcast {

template <int D>
void Simulation<D>::save(BinaryWriter& out) const {
    save_particles(out, p_);
    out.pod(time_);
    out.pod(dt_prev_);
    out.pod(std::uint64_t(steps_));
    out.pod(density_deviation_);
    out.pod(max_density_deviation_);
    out.pod(outflow_mass_);
    out.pod(std::uint64_t(outflow_particles_));
    out.pod(std::uint8_t(inlet_.has_value()));
    if (inlet_) inlet_->save(out);
}

template <int D>
void Simulation<D>::load(BinaryReader& in) {
    p_ = load_particles<D>(in);
    time_ = in.pod<double>();
    dt_prev_ = in.pod<double>();
    steps_ = std::size_t(in.pod<std::uint64_t>());
    density_deviation_ = in.pod<double>();
    max_density_deviation_ = in.pod<double>();
    outflow_mass_ = in.pod<double>();
    outflow_particles_ = std::size_t(in.pod<std::uint64_t>());
    const bool had_inlet = in.pod<std::uint8_t>() != 0;
    if (had_inlet != inlet_.has_value()) in.fail("the saved run and this case differ in having an inlet");
    if (inlet_) inlet_->load(in);
}

template void Simulation<2>::save(BinaryWriter&) const;
template void Simulation<3>::save(BinaryWriter&) const;
template void Simulation<2>::load(BinaryReader&);
template void Simulation<3>::load(BinaryReader&);

}  // namespace sphcast
