#include "sphcast/solver/heat_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sphcast/exec/loops.hpp"
#include "sphcast/integrate/time_step.hpp"
#include "sphcast/neighbours/halo.hpp"
#include "sphcast/physics/heat_conduction.hpp"
#include "sphcast/physics/kernel.hpp"
#include "sphcast/physics/mushy_viscosity.hpp"

namespace sphcast {
namespace {

// Explicit conduction is stable for dt below about 0.15 rho c_p h^2 / k (Cleary & Monaghan
// 1999); 0.1 leaves a margin. In the freezing range dT/dH is below 1/c_p, so c_p is the strictest.
constexpr double conduction_factor = 0.1;

template <int D, class Kernel>
class HeatTransfer final : public Model<D> {
public:
    explicit HeatTransfer(const SolverConfig& c)
        : t_(c.thermal), kernel_(real(c.h)), rest_density_(c.rest_density),
          melt_enthalpy0_(t_.melt.enthalpy(t_.pour_temperature)), mushy_{c.viscosity, c.thermal.rigid_fraction},
          h_(c.h), dp_(c.spacing), viscous_factor_(c.time_step.viscous) {
        const real eta2 = laplacian_eta2(real(c.h));
        melt_melt_ = {HeatConduction::pair_conductivity(t_.melt_conductivity, t_.melt_conductivity), eta2};
        if (t_.conducting_die()) {
            melt_die_ = {HeatConduction::pair_conductivity(t_.melt_conductivity, t_.die_conductivity), eta2};
            die_die_ = {HeatConduction::pair_conductivity(t_.die_conductivity, t_.die_conductivity), eta2};
        }
        const double h2 = c.h * c.h;
        double limit = conduction_factor * h2 * c.rest_density * t_.melt.specific_heat / t_.melt_conductivity;
        if (t_.conducting_die())
            limit = std::min(limit, conduction_factor * h2 * t_.die_density * t_.die_specific_heat / t_.die_conductivity);
        else  // a melt particle takes at most about two patches' worth: h_c over dp of its own
            limit = std::min(limit, conduction_factor * c.spacing * c.rest_density * t_.melt.specific_heat / t_.heat_transfer_coefficient);
        dt_limit_ = limit;
        // Heat moves slowly against sound: conduction is a hundred or a thousand acoustic steps
        // from its stability limit in a casting. The thermal passes then run every `every_`
        // steps (up to 10) with their rates times `every_`, while that many steps of the
        // Courant limit (Eq. 14 with c0) stay within a quarter of the conduction limit; where
        // the conduction limit sets the step (the validation cases), every step.
        const double acoustic = c.time_step.cfl * c.h / c.sound_speed;
        every_ = std::size_t(std::clamp(std::floor(0.25 * limit / acoustic), 1.0, 10.0));
        if (!t_.conducting_die()) face_wet_ = filled_face_fraction<Kernel, D>(kernel_, c.spacing);
    }

    void declare_fields(Particles<D>& p) const override {
        p.fluid.declare_integrated("enthalpy", 1, "enthalpy_rate", false);
        p.fluid.declare({"temperature", FieldType::f32, 1, FieldRole::derived, true, ""});
        p.fluid.declare({"solid_fraction", FieldType::f32, 1, FieldRole::derived, true, ""});
        p.fluid.declare({"volume", FieldType::f32, 1, FieldRole::derived, false, ""});
        if (mushy_.liquid > 0) p.fluid.declare({"viscosity", FieldType::f32, 1, FieldRole::derived, false, ""});
        p.inlet.declare({"temperature", FieldType::f32, 1, FieldRole::derived, false, ""});
        p.inlet.declare({"volume", FieldType::f32, 1, FieldRole::derived, false, ""});
        p.wall.declare({"volume", FieldType::f32, 1, FieldRole::property, false, ""});
        if (!t_.conducting_die()) p.wall.declare({"contact", FieldType::f32, 1, FieldRole::derived, false, ""});
        if (t_.conducting_die()) {
            p.wall.declare_integrated("enthalpy", 1, "enthalpy_rate", false);
            p.wall.declare({"temperature", FieldType::f32, 1, FieldRole::derived, true, ""});
        }
    }

    // The melt starts at the pour temperature and the die at its own (enthalpy 0); a wall
    // particle's volume is its mass at the melt's rest density, as the set-up gave it. The
    // derived fields too, for the snapshot of the start.
    void initialise(Particles<D>& p) override {
        ParticleGroup& w = p.wall;
        const ScalarRef volume = w.scalar("volume");
        const float* mass = w.scalar_data("mass");
        for (std::size_t i = 0; i < w.size(); ++i) volume[i] = real(mass[i] / rest_density_);
        prepare(p);
    }

    // T, solid fraction, volume and viscosity of the state at t, for the flow's passes too (and
    // the die's temperature, so every snapshot shows the state it was written at).
    void prepare(Particles<D>& p) override {
        melt_ = melt_state(p.fluid);
        inlet_ = inlet_state(p.inlet);
        die_ = die_state(p.wall);
    }

    // Every `every_` steps, with the rates scaled by it (zero between).
    double rates(Particles<D>& p, const Neighbours<D>& n, double, std::size_t step) override {
        const double limit = std::min(dt_limit_, viscous_factor_ * viscous_time_step(h_, largest_viscosity_ / rest_density_));
        if (step % every_ != 0) {
            zero_rates(p);
            hold_rigid(p.fluid);
            return limit;
        }
        if (t_.conducting_die() && n.halo) {
            refresh_halo(n.halo, p.wall, {"enthalpy"});
            die_ = die_state(p.wall);  // the ghost copies' from their owners'
        }
        const ThermalView<D> &melt = melt_, &inlet = inlet_, &die = die_;
        const Targets melt_targets{melt.size, halo_markers(p.fluid)};
        const ScalarRef melt_rate = p.fluid.scalar("enthalpy_rate");
        const ScalarRef rho = p.fluid.scalar("density");
        const bool conducting = t_.conducting_die();
        const real t_die = real(t_.die_temperature);
        for_each_particle(melt.size, [&](std::size_t i) { melt_rate[i] = 0; });
        if (!conducting) face_contacts(p.wall, n, melt, die);
        for_each_particle_balanced(melt_targets, [&](std::size_t i) {
            ThermalSums<D, Pack> s{Pack(melt.temperature[i])};
            const Vec<D> x = melt.position[i];
            gather(s, i, x, kernel_, Source<D, CellGrid<D>, ThermalView<D>>{n.fluid, melt.position, melt, true}, melt_melt_);
            gather(s, i, x, kernel_, Source<D, CellGrid<D>, ThermalView<D>>{n.inlet, inlet.position, inlet, false}, melt_melt_);
            const Source<D, CellGrid<D>, ThermalView<D>> walls{n.wall, die.position, die, false};
            real rate;
            if (conducting) {
                gather(s, i, x, kernel_, walls, melt_die_);
                rate = total(s.conduction);
            } else {
                gather(s, i, x, kernel_, walls, InterfaceExchange{});
                rate = total(s.conduction) - total(s.exchange) * (melt.temperature[i] - t_die);
            }
            melt_rate[i] = real(every_) * rate / rho[i];
        });
        if (conducting) die_rates(p, n, melt, die);
        hold_rigid(p.fluid);
        return limit;
    }

private:
    // T, solid fraction, volume and viscosity of every melt particle (ghost copies too) from
    // its state; notes the largest viscosity, for the viscous time step.
    ThermalView<D> melt_state(ParticleGroup& f) {
        ThermalView<D> v{f.size(), vector_field<D>(f, "position"), f.scalar("temperature"), f.scalar("volume"), {}};
        const ScalarRef e = f.scalar("enthalpy"), solid = f.scalar("solid_fraction"), rho = f.scalar("density"), m = f.scalar("mass");
        const ScalarRef mu = f.has("viscosity") ? f.scalar("viscosity") : ScalarRef{};
        largest_viscosity_ = max_over_particles(v.size, [&](std::size_t i) {
            const double H = melt_enthalpy0_ + double(e[i]);
            const double fs = 1 - t_.melt.liquid_fraction(H);
            v.temperature[i] = real(t_.melt.temperature(H));
            solid[i] = real(fs);
            v.volume[i] = m[i] / rho[i];
            if (!mu.v) return 0.0;
            mu[i] = real(mushy_(fs));
            return double(mu[i]);
        });
        return v;
    }

    // Melt past the rigidity fraction stops: held at rest, it stays in the melt (its mass and
    // the cavity it fills) and pushes on the melt around it as a wall of fluid particles does
    // (the dynamic boundary particles of DualSPHysics); it moves again if it remelts.
    void hold_rigid(ParticleGroup& f) const {
        const ScalarRef solid = f.scalar("solid_fraction");
        const VectorRef<D> a = vector_field<D>(f, "acceleration"), v_half = vector_field<D>(f, "velocity_half");
        const VectorRef<D> xsph = f.has("xsph_velocity") ? vector_field<D>(f, "xsph_velocity") : VectorRef<D>{};
        for_each_particle(f.size(), [&](std::size_t i) {
            if (!mushy_.rigid(solid[i])) return;
            a.set(i, Vec<D>{});
            v_half.set(i, Vec<D>{});
            if (xsph.c[0]) xsph.set(i, Vec<D>{});
        });
    }

    ThermalView<D> inlet_state(ParticleGroup& g) const {
        ThermalView<D> v{g.size(), vector_field<D>(g, "position"), g.scalar("temperature"), g.scalar("volume"), {}};
        const ScalarRef rho = g.scalar("density"), m = g.scalar("mass");
        const real pour = real(t_.pour_temperature);
        for_each_particle(v.size, [&](std::size_t i) {
            v.temperature[i] = pour;
            v.volume[i] = m[i] / rho[i];
        });
        return v;
    }

    ThermalView<D> die_state(ParticleGroup& w) const {
        ThermalView<D> v{w.size(), vector_field<D>(w, "position"), {}, w.scalar("volume"), {}};
        if (!t_.conducting_die()) {
            v.contact = w.scalar("contact");
            return v;
        }
        v.temperature = w.scalar("temperature");
        const ScalarRef e = w.scalar("enthalpy");
        for_each_particle(v.size, [&](std::size_t i) { v.temperature[i] = real(die_temperature(t_, e[i])); });
        return v;
    }

    // C_j of each particle of a held die's face (its first row: depth below 3/4 dp) with melt
    // within reach (physics/heat_conduction.hpp); 0 elsewhere.
    void face_contacts(ParticleGroup& w, const Neighbours<D>& n, const ThermalView<D>& melt, const ThermalView<D>& die) const {
        const ScalarRef depth = w.scalar("wall_depth");
        const Targets targets{die.size, halo_markers(w)};
        const double h_c = t_.heat_transfer_coefficient;
        for_each_particle_balanced(die.size, [&](std::size_t j) {
            die.contact[j] = 0;
            if (targets.skips(j) || depth[j] >= real(0.75 * dp_) || !n.wall_near_fluid[n.wall.cell_of(die.position[j])]) return;
            ThermalSums<D, Pack> s{Pack(0)};
            gather(s, j, die.position[j], kernel_, Source<D, CellGrid<D>, ThermalView<D>>{n.fluid, melt.position, melt, false},
                   FaceWetting{});
            const double filled = total(s.filled);
            if (filled <= 0) return;
            const double area = die.volume[j] / dp_, wetting = std::min(1.0, 2 * filled / face_wet_);
            die.contact[j] = real(h_c * area * wetting / filled);
        });
        refresh_halo(n.halo, w, {"contact"});
    }

    // The die's particles within a cell of heat: fluid within a support, or a neighbour cell
    // holding die that has changed temperature. Elsewhere every neighbour is at the die's
    // initial temperature and the rate is exactly zero.
    void zero_rates(Particles<D>& p) const {
        for (ParticleGroup* g : {&p.fluid, &p.wall}) {
            if (!g->has("enthalpy_rate")) continue;
            const ScalarRef rate = g->scalar("enthalpy_rate");
            for_each_particle(g->size(), [&](std::size_t i) { rate[i] = 0; });
        }
    }

    void die_rates(Particles<D>& p, const Neighbours<D>& n, const ThermalView<D>& melt, const ThermalView<D>& die) const {
        ParticleGroup& w = p.wall;
        const ScalarRef e = w.scalar("enthalpy"), rate = w.scalar("enthalpy_rate");
        std::vector<char> heated(die.size);
        for (std::size_t i = 0; i < die.size; ++i) heated[i] = e[i] != 0;
        std::vector<char> active = n.wall.dilate(n.wall.cells_holding(heated));
        for (std::size_t k = 0; k < active.size() && k < n.wall_near_fluid.size(); ++k) active[k] |= n.wall_near_fluid[k];
        const Targets targets{die.size, halo_markers(w)};
        const real rho_c = real(1 / t_.die_density);
        for_each_particle_balanced(die.size, [&](std::size_t i) {
            if (targets.skips(i) || !active[n.wall.cell_of(die.position[i])]) {
                rate[i] = 0;
                return;
            }
            ThermalSums<D, Pack> s{Pack(die.temperature[i])};
            const Vec<D> x = die.position[i];
            gather(s, i, x, kernel_, Source<D, CellGrid<D>, ThermalView<D>>{n.fluid, melt.position, melt, false}, melt_die_);
            gather(s, i, x, kernel_, Source<D, CellGrid<D>, ThermalView<D>>{n.wall, die.position, die, true}, die_die_);
            rate[i] = real(every_) * total(s.conduction) * rho_c;
        });
    }

    ThermalConfig t_;
    Kernel kernel_;
    double rest_density_;
    double melt_enthalpy0_;
    MushyViscosity mushy_;
    double h_, dp_, viscous_factor_;
    double face_wet_ = 1;  // F_wet of a held die's face (physics/heat_conduction.hpp)
    HeatConduction melt_melt_, melt_die_, die_die_;
    double dt_limit_ = std::numeric_limits<double>::infinity();
    std::size_t every_ = 1;  // steps between thermal passes
    ThermalView<D> melt_, inlet_, die_;  // the state at t, from prepare()
    double largest_viscosity_ = 0;
};

}  // namespace

template <int D>
std::shared_ptr<Model<D>> make_heat_transfer(const SolverConfig& c) {
    switch (c.kernel) {
        case KernelChoice::cubic_spline: return std::make_shared<HeatTransfer<D, CubicSplineKernel<D>>>(c);
        case KernelChoice::wendland_c2: return std::make_shared<HeatTransfer<D, WendlandC2Kernel<D>>>(c);
    }
    throw std::logic_error("make_heat_transfer: unknown kernel");
}

template std::shared_ptr<Model<2>> make_heat_transfer<2>(const SolverConfig&);
template std::shared_ptr<Model<3>> make_heat_transfer<3>(const SolverConfig&);

}  // namespace sphcast
