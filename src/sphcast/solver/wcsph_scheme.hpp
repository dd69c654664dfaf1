#pragma once
// Weakly compressible SPH: the scheme of He, Zhou, Cao & Chen (2011) with the continuity
// equation, the symmetric momentum equation with strain-rate viscosity and Monaghan's
// artificial viscosity, Tait's equation of state, Lennard-Jones walls (which here also carry
// the fluid's pressure and, for no-slip, its extrapolated velocity), XSPH and the MLS density
// filter; and as options the density diffusion of Molteni & Colagrossi (2009) or Fourtakas et
// al. (2019) in the continuity equation, the Riemann flux, Morris' laminar viscosity, particle
// shifting and the Wendland C2 kernel (the kernel is the class's template parameter). The
// passes of a step, in order (rates()):
//
//   every mls_interval steps  MLS density of the melt               Eqs. 16-20
//   per particle              Tait pressure of the melt             Eq. 8
//   walls, inlet <- melt      extrapolated pressure                 (physics/wall_pressure.hpp)
//   walls <- melt, walls      no-slip velocity                      (physics/no_slip.hpp)
//   melt <- all               density rate (and its diffusion),     Eqs. 5, 6, 7, 9, 21, 14
//                             strain rate (or Morris' viscous term),
//                             pressure and artificial viscosity,
//                             walls' Eq. 9, XSPH, Courant limit
//                             and the concentration gradient for particle shifting
//   melt near a free surface  shifting along it                     (physics/particle_shifting.hpp)
//   melt <- all               the shift's part of Eq. 5 (without    (physics/particle_shifting.hpp)
//                             the strain-rate passes)
//   walls, inlet <- all       strain rate (no-slip walls, inlet)    (for Eq. 6 on the strain rate)
//   melt <- all               viscous stress (and the shift's part  Eq. 6, then the force limit of Eq. 14
//                             of Eq. 5: one pass fewer)
//
// Which terms act between which groups is written out in the constructor; the options
// (artificial viscosity, XSPH, density diffusion, the viscous form, shifting, no-slip, wall
// pressure) are resolved there once, into compile-time term lists, so no neighbour loop tests them.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "sphcast/core/flags.hpp"
#include "sphcast/exec/loops.hpp"
#include "sphcast/integrate/time_step.hpp"
#include "sphcast/physics/artificial_viscosity.hpp"
#include "sphcast/physics/continuity.hpp"
#include "sphcast/physics/density_diffusion.hpp"
#include "sphcast/physics/equation_of_state.hpp"
#include "sphcast/physics/kernel.hpp"
#include "sphcast/physics/laminar_viscosity.hpp"
#include "sphcast/physics/flow_fields.hpp"
#include "sphcast/physics/lennard_jones.hpp"
#include "sphcast/physics/mls.hpp"
#include "sphcast/physics/momentum.hpp"
#include "sphcast/physics/no_slip.hpp"
#include "sphcast/physics/particle_shifting.hpp"
#include "sphcast/physics/riemann.hpp"
#include "sphcast/physics/strain_rate.hpp"
#include "sphcast/physics/wall_pressure.hpp"
#include "sphcast/physics/xsph.hpp"
#include "sphcast/solver/scheme.hpp"

namespace sphcast {

template <int D, class Kernel>
class WcsphScheme final : public Scheme<D> {
public:
    // What the first fluid pass gathers for one particle i: its own values and the sums.
    template <class R>
    struct FluidSums {
        Vec<D, R> v_i;
        R rho_i, c_i, p_i, p_over_rho2_i, mu_i;
        R density_rate{};                       // Eq. 5
        SymTensor<D, R> strain{};               // for Eq. 6
        R divergence{};
        Vec<D, R> acceleration{};               // Eqs. 6 (pressure), 7, 9
        Vec<D, R> xsph{};                       // Eq. 21
        R max_approach{};                       // max_j -phi_ij, Eq. 14
        Vec<D, R> shift_gradient{}, concentration_gradient{};  // particle shifting
        R position_divergence{};
    };
    // The strain rate of a wall or inlet particle.
    template <class R>
    struct StrainSums {
        Vec<D, R> v_i;
        SymTensor<D, R> strain{};
        R divergence{};
    };
    // The viscous part of Eq. 6 for a fluid particle.
    template <class R>
    struct ViscousSums {
        R mu_over_rho2_i;
        SymTensor<D, R> eps_i;
        Vec<D, R> acceleration{};
        Vec<D, R> shift_i{};   // with particle shifting, its part of Eq. 5
        R density_rate{};
    };
    template <class R>
    struct SurfaceSums {  // shifting near a free surface
        R surface_weight{};
        Vec<D, R> towards_surface{};
    };
    template <class R>
    struct ShiftSums {  // the shift in the continuity equation
        Vec<D, R> shift_i;
        R density_rate{};
    };
    template <class R>
    struct ShepardSums {  // wall pressure
        R sum{}, weight{};
    };
    template <class R>
    struct NoSlipSums {
        R depth;
        Vec<D, R> normal;
        Vec<D, R> sum{};
        R weight{};
    };

    explicit WcsphScheme(const SolverConfig& c)
        : c_(c), kernel_(real(c.h)), eos_(real(c.rest_density), real(c.sound_speed), real(c.gamma)) {
        for (int a = 0; a < D; ++a) gravity_[a] = real(c.gravity[a]);
        if (strain_rate_viscosity()) read_after_fluid_pass_.push_back("strain_rate");
        if (c.shifting.enabled) read_after_fluid_pass_.push_back("position_divergence");
        const ArtificialViscosity av{real(c.h), real(c.av_alpha), real(c.av_beta), eos_};
        const Xsph xsph{real(c.xsph_epsilon)};
        const real delta = real(c.density_diffusion_delta);
        const DensityDiffusion<D, false> molteni{delta, real(c.h), real(c.sound_speed), gravity_, eos_};
        const DensityDiffusion<D, true> fourtakas{delta, real(c.h), real(c.sound_speed), gravity_, eos_};
        // 0-2: the paper's flux with the density diffusion of that DensityDiffusionChoice; 3: Riemann.
        const int flux = c.flux == FluxChoice::riemann ? 3 : int(c.density_diffusion);
        const RiemannFlux<D> riemann{eos_, gravity_};
        const ParticleShifting shifting{real(c.shifting.anti_clumping), 1 / kernel_.value(real(c.spacing))};
        const WallRepulsion walls{c.lj};
        const InletRepulsion control{c.lj};
        const LaminarViscosity<false> laminar{real(c.viscosity), laplacian_eta2(real(c.h))};
        const LaminarViscosity<true> laminar_own{laminar.mu, laminar.eta2};
        // 0: the strain rate for Eq. 6; 1: Morris' term; 2: Morris' term with each melt
        // particle's viscosity (heat transfer declares it, solver/heat_transfer.cpp).
        viscous_kind_ = !morris_viscosity() ? 0 : c.thermal.enabled ? 2 : 1;
        // Pass 1 for the melt: what acts from each group.
        with_choice<3>([&](auto viscous_choice) {
        with_choice<4>([&](auto flux_kind) {
        with_flags([&](auto use_av, auto use_xsph, auto use_shifting) {
            constexpr int kind = decltype(flux_kind)::value, viscous = decltype(viscous_choice)::value;
            constexpr bool strain = viscous == 0;
            constexpr bool with_shifting = decltype(use_shifting)::value;
            constexpr bool with_riemann = kind == 3, with_paper = !with_riemann;
            constexpr bool with_av = decltype(use_av)::value && with_paper, with_xsph = decltype(use_xsph)::value;
            constexpr bool with_diffusion = kind == int(DensityDiffusionChoice::molteni);
            constexpr bool with_hydrostatic = kind == int(DensityDiffusionChoice::fourtakas);
            auto moving = [=, this](FluidSums<Pack>& s, std::size_t i, const Vec<D>& x, const CellGrid<D>& grid,
                                    const FlowView<D>& j, bool self, const auto&... more) {
                gather(s, i, x, kernel_, source(grid, j, self), term_if<strain>(StrainRate{}), term_if<with_paper>(Continuity{}),
                       term_if<with_paper>(PressureGradient{}), term_if<with_av>(av), term_if<with_riemann>(riemann),
                       term_if<with_xsph>(xsph), term_if<with_diffusion>(molteni), term_if<with_hydrostatic>(fourtakas),
                       term_if<with_shifting>(shifting), more...);
            };
            // The inlet and the walls stay liquid: their viscosity is the melt's as poured.
            from_fluid_ = [=, this](FluidSums<Pack>& s, std::size_t i, const Vec<D>& x) {
                moving(s, i, x, nb_->fluid, fluid_, true, term_if<viscous == 1>(laminar), term_if<viscous == 2>(laminar_own));
            };
            from_inlet_ = [=, this](FluidSums<Pack>& s, std::size_t i, const Vec<D>& x) {
                moving(s, i, x, nb_->inlet, inlet_, false, control, term_if<!strain>(laminar));
            };
        }, c.artificial_viscosity, c.xsph_epsilon > 0, c.shifting.enabled);
        }, flux);
        }, viscous_kind_);
        // The walls shear with the strain rate or with Morris' term at the melt's viscosity as poured.
        with_flags([&](auto use_wall_pressure, auto use_no_slip, auto use_shifting, auto use_strain) {
            constexpr bool pushes = decltype(use_wall_pressure)::value, shears = decltype(use_no_slip)::value;
            constexpr bool strain = decltype(use_strain)::value;
            from_wall_ = [=, this](FluidSums<Pack>& s, std::size_t i, const Vec<D>& x) {
                gather(s, i, x, kernel_, source(nb_->wall, wall_, false), walls,
                       term_if<pushes>(ContinuityAgainstWalls{}), term_if<pushes>(PressureGradient{}),
                       term_if<shears && strain>(StrainRate{}), term_if<shears && !strain>(laminar),
                       term_if<decltype(use_shifting)::value>(shifting));
            };
        }, c.wall_pressure, c.no_slip, c.shifting.enabled, viscous_kind_ == 0);
    }

    void declare_fields(Particles<D>& p) const override {
        declare_flow_fields(p, FlowFieldOptions{strain_rate_viscosity(), c_.xsph_epsilon > 0, c_.no_slip, c_.shifting.enabled});
    }

    real support() const override { return kernel_.support(); }

    StepLimits rates(Particles<D>& p, const Neighbours<D>& nb, std::size_t step) override {
        nb_ = &nb;
        fluid_ = flow_view<D>(p.fluid);
        inlet_ = flow_view<D>(p.inlet);
        wall_ = flow_view<D>(p.wall);
        if (viscous_kind_ == 2 && !p.fluid.has("viscosity"))
            throw std::logic_error("Morris' viscous term per particle, but the melt has no viscosity field");
        // In a distributed run each pass computes this process's particles, and the ghost
        // copies of the neighbours' particles then take the fields a later pass reads.
        const Halo* halo = nb.halo;
        if (c_.mls && step > 0 && step % std::size_t(c_.mls_interval) == 0) {
            mls_density_filter(p);                                                        // Eqs. 16-20
            refresh_halo(halo, p.fluid, {"density"});
        }
        // A posted refresh travels while the next pass over the melt computes the particles that
        // read no ghost (exec/parallel_for.hpp); that pass then awaits it.
        StepLimits limits;
        limits.density_deviation = tait_pressures();                                      // Eq. 8
        if (c_.wall_pressure) wall_pressures();
        if (c_.no_slip) no_slip_velocities(p);  // its own refreshes would complete the one below early
        if (c_.wall_pressure) {
            post_halo(halo, p.wall, {"pressure", "density"});
            refresh_halo(halo, p.inlet, {"pressure", "density"});
        }
        std::tie(limits.courant, limits.force) = fluid_rates();                           // Eqs. 5-7, 9, 21, 14
        if (c_.shifting.enabled) {
            refresh_halo(halo, p.fluid, read_after_fluid_pass_);  // the surface pass reads every neighbour's
            shifting_near_free_surface();
            post_halo(halo, p.fluid, {"shifting_velocity"});
            if (!strain_rate_viscosity()) shift_in_continuity();  // else in the viscous pass, over the same neighbours
        } else {
            post_halo(halo, p.fluid, read_after_fluid_pass_);
        }
        if (strain_rate_viscosity()) {
            boundary_strain_rates();  // reads the melt's velocities only
            if (c_.no_slip) post_halo(halo, p.wall, {"strain_rate"});
            refresh_halo(halo, p.inlet, {"strain_rate"});
            limits.force = viscous_rates();                                               // Eqs. 6, 14
        }
        if (halo) halo->arrive();  // nothing is left in flight for the models' passes
        return limits;
    }

private:
    // Eq. 6's viscous part on the strain rate, in passes of its own; Morris' term rides in pass 1.
    bool strain_rate_viscosity() const { return c_.viscosity > 0 && c_.viscous_form == ViscousForm::strain_rate; }
    bool morris_viscosity() const { return c_.viscosity > 0 && c_.viscous_form == ViscousForm::morris; }

    Source<D, CellGrid<D>, FlowView<D>> source(const CellGrid<D>& grid, const FlowView<D>& v, bool self) const {
        return {grid, v.position, v, self};
    }

    // The melt a pass computes; while refreshes are in flight, its interior first.
    Targets melt_targets() const {
        Targets t = fluid_.targets();
        if (const Halo* halo = nb_->halo; halo && halo->in_flight()) {
            t.edge = fluid_.edge;
            t.progress = [halo] { halo->progress(); };
            t.arrive = [halo] { halo->arrive(); };
        }
        return t;
    }

    bool near_fluid(const std::vector<char>& cells, const CellGrid<D>& grid, const FlowView<D>& v, std::size_t i) const {
        return cells[grid.cell_of(v.position[i])] != 0;
    }

    // Eq. 8 for the melt, ghost copies too (their density is their owner's); returns the
    // largest |rho / rho0 - 1|.
    double tait_pressures() {
        const FlowView<D>& f = fluid_;
        return max_over_particles(f.size, [&](std::size_t i) {
            f.pressure[i] = eos_.tait_pressure(f.density[i]);
            return std::abs(double(f.density[i] / eos_.rho0 - 1));
        });
    }

    // f(g, i) for every particle of the walls and then of the inlet set, in one loop.
    template <class F>
    void for_each_boundary_particle(F&& f) const {
        const Targets walls = wall_.targets(), inlet = inlet_.targets();
        for_each_particle_balanced(walls.size + inlet.size, [&](std::size_t k) {
            if (k < walls.size) { if (!walls.skips(k)) f(wall_, nb_->wall_near_fluid, nb_->wall, k); }
            else if (!inlet.skips(k - walls.size)) f(inlet_, nb_->inlet_near_fluid, nb_->inlet, k - walls.size);
        });
    }

    // Walls and inlet particles with fluid within reach take its pressure.
    void wall_pressures() {
        const ExtrapolatedPressure<D> term{gravity_};
        for_each_boundary_particle([&](const FlowView<D>& g, const std::vector<char>& near, const CellGrid<D>& grid, std::size_t i) {
            if (!near_fluid(near, grid, g, i)) {
                g.pressure[i] = 0;
                g.density[i] = eos_.rho0;
                return;
            }
            ShepardSums<Pack> s;
            gather(s, i, g.position[i], kernel_, source(nb_->fluid, fluid_, false), term);
            const auto [pressure, density] = ExtrapolatedPressure<D>::finish(s.sum, s.weight, eos_);
            g.pressure[i] = pressure;
            g.density[i] = density;
        });
    }

    void no_slip_velocities(Particles<D>& p) {
        const FlowView<D>& w = wall_;
        const NoSlipFromFluid from_fluid{real(0.5) * c_.lj.r0};
        auto start = [&](std::size_t i) {
            NoSlipSums<Pack> s;
            s.depth = w.wall_depth[i];
            s.normal = broadcast<Pack>(w.wall_normal[i]);
            return s;
        };
        auto finish = [&](const NoSlipSums<Pack>& s, std::size_t i) {
            const real weight = total(s.weight);
            Vec<D> v{};
            if (weight > 0)
                for (int a = 0; a < D; ++a) v[a] = total(s.sum[a]) / weight;
            w.velocity.set(i, v);
            return weight > 0;
        };
        for_each_particle_balanced(w.targets(), [&](std::size_t i) {
            const bool near = near_fluid(nb_->wall_near_fluid, nb_->wall, w, i);
            if (w.wall_depth[i] <= 0 || !near) {  // on the surface, or no fluid in reach
                w.velocity.set(i, Vec<D>{});
                w.sees_fluid[i] = near;
                return;
            }
            NoSlipSums<Pack> s = start(i);
            gather(s, i, w.position[i], kernel_, source(nb_->fluid, fluid_, false), from_fluid);
            w.sees_fluid[i] = finish(s, i);
        });
        refresh_halo(nb_->halo, p.wall, {"velocity", "sees_fluid"});
        // Only walls that a fluid-seeing wall can reach matter (for that wall's strain rate).
        std::vector<char> seeing(w.size);
        for (std::size_t i = 0; i < w.size; ++i) seeing[i] = w.sees_fluid[i] > 0 && w.wall_depth[i] > 0;
        const std::vector<char> near_seeing = nb_->wall.dilate(nb_->wall.cells_holding(seeing));
        for_each_particle_balanced(w.targets(), [&](std::size_t i) {
            if (w.sees_fluid[i] > 0 || w.wall_depth[i] <= 0) return;
            if (!near_seeing[nb_->wall.cell_of(w.position[i])]) return;  // already at rest
            NoSlipSums<Pack> s = start(i);
            gather(s, i, w.position[i], kernel_, source(nb_->wall, wall_, true), NoSlipFromWalls{});
            finish(s, i);
        });
        post_halo(nb_->halo, p.wall, {"velocity"});  // read by the melt's pass
    }

    // Pass 1 over the melt; returns the smallest Courant and force limits of Eq. 14 (the force
    // limit without the viscous part, which the viscous pass adds).
    std::pair<double, double> fluid_rates() {
        const FlowView<D>& f = fluid_;
        // The Riemann flux's dissipation, beta rho c (U_L - U_R) / 2 with its limiter beta <= 1,
        // is an artificial viscosity of alpha up to 1 in Eq. 14: at the paper's alpha the 3D tank
        // at rest went unstable within 15 ms.
        const bool riemann = c_.flux == FluxChoice::riemann, av = c_.artificial_viscosity && !riemann;
        const double alpha = riemann ? 1.0 : (av ? c_.av_alpha : 0), beta = av ? c_.av_beta : 0;
        return min_pair_over_particles(melt_targets(), [&](std::size_t i) {
            FluidSums<Pack> s;
            const real rho = f.density[i];
            s.v_i = broadcast<Pack>(f.velocity[i]);
            s.rho_i = rho;
            s.c_i = eos_.sound_speed(rho);
            s.p_i = f.pressure[i];
            s.p_over_rho2_i = f.pressure[i] / (rho * rho);
            s.mu_i = f.viscosity.v ? f.viscosity[i] : real(c_.viscosity);
            const Vec<D> x = f.position[i];
            from_fluid_(s, i, x);
            from_inlet_(s, i, x);
            from_wall_(s, i, x);
            f.density_rate[i] = total(s.density_rate);
            if (f.strain_rate.c[0]) f.strain_rate.set(i, StrainRate::finish<D>(s.strain, s.divergence));
            Vec<D> acc = gravity_;
            for (int a = 0; a < D; ++a) acc[a] += total(s.acceleration[a]);
            f.acceleration.set(i, acc);
            if (f.xsph_velocity.c[0]) {
                Vec<D> xs;
                for (int a = 0; a < D; ++a) xs[a] = total(s.xsph[a]);
                f.xsph_velocity.set(i, xs);
            }
            if (f.shifting_velocity.c[0]) {
                const real divergence = total(s.position_divergence);
                Vec<D> g, normal;
                for (int a = 0; a < D; ++a) {
                    g[a] = total(s.shift_gradient[a]);
                    normal[a] = total(s.concentration_gradient[a]);
                }
                f.position_divergence[i] = divergence;
                const Vec<D> u = shifting_velocity<D>(shift_a_h(), f.velocity[i], g);
                f.shifting_velocity.set(i, divergence < real(c_.shifting.surface_threshold) ? along_surface(u, normal) : u);
            }
            return std::pair{courant_time_step(kernel_.h, eos_.sound_speed(rho), alpha, beta, largest(s.max_approach)),
                             force_time_step(kernel_.h, norm(acc))};
        });
    }

    real shift_a_h() const { return real(c_.shifting.coefficient) * kernel_.h; }

    // Particles with a free-surface particle within reach shift only along the surface, whose
    // normal points towards those particles (pass 1 did this for the surface particles).
    void shifting_near_free_surface() {
        const FlowView<D>& f = fluid_;
        const real threshold = real(c_.shifting.surface_threshold);
        std::vector<char> surface(f.size);
        for_each_particle(f.size, [&](std::size_t i) { surface[i] = f.position_divergence[i] < threshold; });
        const std::vector<char> near = nb_->fluid.dilate(nb_->fluid.cells_holding(surface));
        const TowardsFreeSurface term{threshold};
        for_each_particle_balanced(f.targets(), [&](std::size_t i) {
            if (surface[i] || !near_fluid(near, nb_->fluid, f, i)) return;
            SurfaceSums<Pack> s;
            gather(s, i, f.position[i], kernel_, source(nb_->fluid, fluid_, true), term);
            if (!(total(s.surface_weight) > 0)) return;
            Vec<D> normal;
            for (int a = 0; a < D; ++a) normal[a] = total(s.towards_surface[a]);
            f.shifting_velocity.set(i, along_surface(f.shifting_velocity[i], normal));
        });
    }

    void shift_in_continuity() {
        const FlowView<D>& f = fluid_;
        for_each_particle_balanced(melt_targets(), [&](std::size_t i) {
            ShiftSums<Pack> s;
            s.shift_i = broadcast<Pack>(f.shifting_velocity[i]);
            const Vec<D> x = f.position[i];
            gather(s, i, x, kernel_, source(nb_->fluid, fluid_, true), ShiftInContinuity<true>{});
            gather(s, i, x, kernel_, source(nb_->inlet, inlet_, false), ShiftInContinuity<false>{});
            gather(s, i, x, kernel_, source(nb_->wall, wall_, false), ShiftInContinuity<false>{});
            f.density_rate[i] += total(s.density_rate);
        });
    }

    // Strain rates of the no-slip walls that see fluid and of the inlet particles near it.
    void boundary_strain_rates() {
        auto strain = [&](const FlowView<D>& g, std::size_t i) {
            StrainSums<Pack> s;
            s.v_i = broadcast<Pack>(g.velocity[i]);
            const Vec<D> x = g.position[i];
            gather(s, i, x, kernel_, source(nb_->fluid, fluid_, false), StrainRate{});
            gather(s, i, x, kernel_, source(nb_->inlet, inlet_, &g == &inlet_), StrainRate{});
            if (c_.no_slip) gather(s, i, x, kernel_, source(nb_->wall, wall_, &g == &wall_), StrainRate{});
            g.strain_rate.set(i, StrainRate::finish<D>(s.strain, s.divergence));
        };
        for_each_boundary_particle([&](const FlowView<D>& g, const std::vector<char>& near, const CellGrid<D>& grid, std::size_t i) {
            const bool needed = &g == &wall_ ? c_.no_slip && wall_.sees_fluid[i] > 0 : near_fluid(near, grid, g, i);
            if (needed) strain(g, i);
        });
    }

    // Pass 2 over the melt: the viscous part of Eq. 6, which reads the neighbours' strain rates;
    // returns the smallest force limit of Eq. 14.
    // The melt's own viscosity is one number, or with heat transfer each particle's (set by the
    // model's state pass, solver/heat_transfer.hpp); the inlet and the walls stay liquid.
    // With particle shifting the pass also adds the shift's part of Eq. 5, over the same neighbours.
    double viscous_rates() {
        return with_flags([&](auto shifts) {
            constexpr bool with_shifting = decltype(shifts)::value;
            return fluid_.viscosity.v ? viscous_rates<with_shifting>(ViscousStress<true>{})
                                      : viscous_rates<with_shifting>(ViscousStress<false>{real(c_.viscosity)});
        }, c_.shifting.enabled);
    }

    template <bool Shifts, class MeltTerm>
    double viscous_rates(const MeltTerm& melt) {
        const FlowView<D>& f = fluid_;
        const ViscousStress<false> term{real(c_.viscosity)};
        const real mu = real(c_.viscosity);
        const auto shift_from_fluid = term_if<Shifts>(ShiftInContinuity<true>{});
        const auto shift_from_rest = term_if<Shifts>(ShiftInContinuity<false>{});
        return min_over_particles(melt_targets(), [&](std::size_t i) {
            ViscousSums<Pack> s;
            const real rho = f.density[i];
            s.mu_over_rho2_i = (f.viscosity.v ? f.viscosity[i] : mu) / (rho * rho);
            const SymTensor<D> eps = f.strain_rate[i];
            for (int k = 0; k < sym_size<D>; ++k) s.eps_i.c[k] = eps.c[k];
            if constexpr (Shifts) s.shift_i = broadcast<Pack>(f.shifting_velocity[i]);
            const Vec<D> x = f.position[i];
            gather(s, i, x, kernel_, source(nb_->fluid, fluid_, true), melt, shift_from_fluid);
            gather(s, i, x, kernel_, source(nb_->inlet, inlet_, false), term, shift_from_rest);
            if (c_.no_slip) gather(s, i, x, kernel_, source(nb_->wall, wall_, false), term, shift_from_rest);
            else if constexpr (Shifts) gather(s, i, x, kernel_, source(nb_->wall, wall_, false), shift_from_rest);
            if constexpr (Shifts) f.density_rate[i] += total(s.density_rate);
            Vec<D> acc = f.acceleration[i];
            for (int a = 0; a < D; ++a) acc[a] += total(s.acceleration[a]);
            f.acceleration.set(i, acc);
            return force_time_step(kernel_.h, norm(acc));
        });
    }

    // Eqs. 16-20: the MLS density replaces the density at t; the half-step density is shifted by
    // the same amount so the leapfrog goes on from the filtered field.
    void mls_density_filter(Particles<D>& p) {
        const FlowView<D>& f = fluid_;
        std::vector<real> filtered(f.size);
        for_each_particle_balanced(f.targets(), [&](std::size_t i) {
            filtered[i] = mls_density<D>(i, f.position[i], kernel_, source(nb_->fluid, fluid_, false),
                                         source(nb_->inlet, inlet_, false));
        });
        ScalarRef half = p.fluid.scalar("density_half");
        for_each_particle(f.targets(), [&](std::size_t i) {
            half[i] += filtered[i] - f.density[i];
            f.density[i] = filtered[i];
        });
    }

    SolverConfig c_;
    Kernel kernel_;
    TaitEquationOfState eos_;
    Vec<D> gravity_{};
    // What the fluid pass writes that a later pass reads of its neighbours.
    FieldNames read_after_fluid_pass_;
    int viscous_kind_ = 0;  // pass 1's viscous term (the constructor)
    const Neighbours<D>* nb_ = nullptr;
    FlowView<D> fluid_, inlet_, wall_;
    std::function<void(FluidSums<Pack>&, std::size_t, const Vec<D>&)> from_fluid_, from_inlet_, from_wall_;
};

// The scheme with the given kernel; instantiated once per dimension and kernel, each in its own
// translation unit (solver/wcsph_<D>d_<kernel>.cpp), so that they compile in parallel.
template <int D, class Kernel>
std::unique_ptr<Scheme<D>> make_wcsph_scheme(const SolverConfig& c) {
    return std::make_unique<WcsphScheme<D, Kernel>>(c);
}

}  // namespace sphcast
