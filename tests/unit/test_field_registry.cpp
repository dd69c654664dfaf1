// A new field and a new term added from outside the solver, as a model (solver/model.hpp):
// a tracer c that marks where each parcel of melt came from, with the diffusion term of
// Cleary & Monaghan (1999). Declared once, the tracer is integrated by the leapfrog, sorted
// with its particles, written to the VTU and kept in checkpoints, with no change anywhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "sphcast/core/archive.hpp"
#include "sphcast/exec/loops.hpp"
#include "sphcast/output/vtu.hpp"
#include "sphcast/physics/kernel.hpp"
#include "sphcast/solver/add_particles.hpp"
#include "sphcast/solver/simulation.hpp"

#include "../support/kept_fields.hpp"
#include "../support/temp_dir.hpp"
#include "../support/vtk_reader.hpp"

namespace sphcast {
namespace {

// The fields the tracer's term reads of its neighbours: the model's own view, staged by the
// loop layer as FlowView is.
struct TracerView {
    VectorRef<2> position;
    ScalarRef tracer, mass, density;

    static constexpr unsigned reads_tracer = 1, reads_mass = 2, reads_density = 4;
    template <class Self, class F>
    static void columns_of(Self& v, unsigned reads, F&& f) {
        if (reads & reads_tracer) f(v.tracer.v);
        if (reads & reads_mass) f(v.mass.v);
        if (reads & reads_density) f(v.density.v);
    }
    template <class F> void for_each_column(unsigned reads, F&& f) { columns_of(*this, reads, f); }
    template <class F> void for_each_column(unsigned reads, F&& f) const { columns_of(*this, reads, f); }
    static constexpr int columns(unsigned reads) { return std::popcount(reads); }
};

// dc_i/dt = sum_j 2 kappa (m_j / rho_ij) (c_i - c_j) x_ij . grad_i W_ij / (r^2 + 0.01 h^2), a
// diffusivity kappa with rho_ij the pair's mean density: m_i dc_i/dt and m_j dc_j/dt cancel,
// so it keeps sum m c; zero for kappa = 0 or a uniform c.
struct TracerDiffusion {
    static constexpr unsigned reads = TracerView::reads_tracer | TracerView::reads_mass | TracerView::reads_density;
    real kappa = 0, h = 0;

    template <int D, class R, class S>
    void pair(S& s, const Pair<D, R>& p, const TracerView& j) const {
        const R rho_j = p.of(j.density);
        const R flux = (4 * kappa) * p.of(j.mass) / (s.rho_i + rho_j) * (s.c_i - p.of(j.tracer)) * dot(p.x_ij, p.grad_w()) /
                       (p.r2 + real(0.01) * h * h);
        add_where(p.near, s.rate, flux);
    }
};

class TracerModel final : public Model<2> {
public:
    explicit TracerModel(real kappa, real h) : term_{kappa, h}, kernel_(h) {}

    void declare_fields(Particles<2>& p) const override { p.fluid.declare_integrated("tracer", 1, "tracer_rate", true); }

    double rates(Particles<2>& p, const Neighbours<2>& n, double, std::size_t) override {
        ParticleGroup& f = p.fluid;
        TracerView v{vector_field<2>(f, "position"), f.scalar("tracer"), f.scalar("mass"), f.scalar("density")};
        const ScalarRef rate = f.scalar("tracer_rate");
        const Source<2, CellGrid<2>, TracerView> fluid{n.fluid, v.position, v, true};
        for_each_particle_balanced(f.size(), [&](std::size_t i) {
            struct Sums { Pack c_i, rho_i, rate{}; } s{Pack(v.tracer[i]), Pack(v.density[i])};
            gather(s, i, v.position[i], kernel_, fluid, term_);
            rate[i] = total(s.rate);
        });
        return std::numeric_limits<double>::infinity();
    }

private:
    TracerDiffusion term_;
    CubicSplineKernel<2> kernel_;
};

constexpr double dp = 0.004;

SolverConfig config() {
    SolverConfig c;
    c.spacing = dp;
    c.h = 1.3 * dp;
    c.sound_speed = 20;
    c.lj = {real(4.0), real(dp), 12, 4};
    return c;
}

// A 2D water column (15 x 30 particles) collapsing in a tank of three wall rows.
Particles<2> dam(const SolverConfig& c, const Models<2>& models) {
    Particles<2> p = make_particles<2>(c, models);
    const real m = real(1000 * dp * dp);
    for (int i = -2; i <= 40; ++i)
        for (int j = -2; j <= 40; ++j) {
            const bool wall = i <= 0 || i >= 38 || j <= 0;
            const int depth = std::max({-i, i - 38, -j, 0});
            const Vec<2> n = i <= 0 ? Vec<2>{{1, 0}} : i >= 38 ? Vec<2>{{-1, 0}} : Vec<2>{{0, 1}};
            if (wall) add_wall_particle<2>(p, Vec<2>{{real(i * dp), real(j * dp)}}, m, 1000, n, real(depth * dp));
            else if (i <= 15 && j <= 30) add_fluid_particle<2>(p, Vec<2>{{real(i * dp), real(j * dp)}}, Vec<2>{}, m, 1000);
        }
    return p;
}

// The tracer's initial value of each particle, by id: parcels marked 1, 2, ... 7.
real mark(std::uint32_t id) { return real(1 + id % 7); }

void mark_tracer(Particles<2>& p, bool uniform) {
    ParticleGroup& f = p.fluid;
    const std::uint32_t* id = integer_field<std::uint32_t>(f, "id");
    for (std::size_t i = 0; i < f.size(); ++i) f.scalar("tracer")[i] = f.scalar("tracer_half")[i] = uniform ? 3.0f : mark(id[i]);
}

Simulation<2> tracer_run(real kappa, bool uniform) {
    const SolverConfig c = config();
    const Models<2> models{std::make_shared<TracerModel>(kappa, real(c.h))};
    Particles<2> p = dam(c, models);
    mark_tracer(p, uniform);
    return Simulation<2>(c, std::move(p), Domain<2>{}, std::nullopt, models);
}

double tracer_total(const ParticleGroup& f) {
    double sum = 0;
    for (std::size_t i = 0; i < f.size(); ++i) sum += double(f.scalar_data("mass")[i]) * f.scalar_data("tracer")[i];
    return sum;
}

// Without diffusion the tracer is carried with the flow: every particle keeps its own mark
// while the column collapses and the particles are re-sorted.
TEST(FieldRegistry, PassiveTracerStaysOnEveryParticleAsTheFlowMovesIt) {
    Simulation<2> sim = tracer_run(0, false);
    std::map<std::uint32_t, Vec<2>> start;
    const ParticleGroup& f = sim.particles().fluid;
    for (std::size_t i = 0; i < f.size(); ++i) start[integer_field<std::uint32_t>(f, "id")[i]] = vector_at<2>(f, "position", i);
    for (int s = 0; s < 600; ++s) sim.step(1.0);
    const std::uint32_t* id = integer_field<std::uint32_t>(f, "id");
    double moved = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_EQ(f.scalar_data("tracer")[i], mark(id[i])) << "id " << id[i];
        moved = std::max(moved, double(norm(vector_at<2>(f, "position", i) - start.at(id[i]))));
    }
    EXPECT_GT(moved, 2 * dp) << "the column did not collapse: the test shows nothing";
}

// With diffusion a uniform tracer stays uniform, and a marked one spreads (its spread about
// the mean falls) while sum m c is conserved: the term acts, and through the leapfrog.
TEST(FieldRegistry, TracerDiffusionKeepsAUniformFieldAndConservesTheTotal) {
    const real kappa = real(3e-4);  // m^2/s: sqrt(kappa t) about one and a half spacings over the run
    Simulation<2> uniform = tracer_run(kappa, true);
    for (int s = 0; s < 100; ++s) uniform.step(1.0);
    for (std::size_t i = 0; i < uniform.particles().fluid.size(); ++i)
        EXPECT_NEAR(uniform.particles().fluid.scalar_data("tracer")[i], 3.0, 3e-6);

    Simulation<2> marked = tracer_run(kappa, false);
    auto spread = [](const ParticleGroup& f) {
        double m = 0, s = 0;
        for (std::size_t i = 0; i < f.size(); ++i) m += f.scalar_data("tracer")[i];
        m /= double(f.size());
        for (std::size_t i = 0; i < f.size(); ++i) s += std::pow(f.scalar_data("tracer")[i] - m, 2);
        return std::sqrt(s / double(f.size()));
    };
    const double total0 = tracer_total(marked.particles().fluid), spread0 = spread(marked.particles().fluid);
    for (int s = 0; s < 100; ++s) marked.step(1.0);
    EXPECT_NEAR(tracer_total(marked.particles().fluid), total0, 1e-6 * total0);
    EXPECT_LT(spread(marked.particles().fluid), 0.8 * spread0);
}

// The VTU holds the tracer of every melt particle, as VTK reads it, and zeros for the walls.
TEST(FieldRegistry, TracerIsWrittenToTheVtu) {
    Simulation<2> sim = tracer_run(0, false);
    for (int s = 0; s < 20; ++s) sim.step(1.0);
    test::TempDir dir;
    const auto file = dir.path() / "tracer.vtu";
    write_vtu(file, sim.particles(), sim.time());
    const test::VtkView v = test::read_with_vtk(file);
    ASSERT_EQ(v.components.at("tracer"), 1);
    const std::vector<double>& tracer = v.arrays.at("tracer");
    const std::vector<double>& ids = v.arrays.at("id");
    const std::vector<double>& kind = v.arrays.at("kind");
    ASSERT_EQ(tracer.size(), sim.particles().size());
    std::size_t fluid = 0;
    for (std::size_t k = 0; k < tracer.size(); ++k) {
        if (kind[k] == double(Kind::fluid)) {
            EXPECT_EQ(tracer[k], mark(std::uint32_t(ids[k])));
            ++fluid;
        } else {
            EXPECT_EQ(tracer[k], 0.0);
        }
    }
    EXPECT_EQ(fluid, sim.particles().fluid.size());
}

// A run saved and resumed with the tracer goes on bit for bit; a checkpoint of a run without
// the tracer is refused, naming the fields.
TEST(FieldRegistry, TracerIsCheckpointedAndAForeignCheckpointRefused) {
    const real kappa = real(1e-4);
    Simulation<2> straight = tracer_run(kappa, false), stopped = tracer_run(kappa, false), resumed = tracer_run(kappa, false);
    for (int s = 0; s < 60; ++s) stopped.step(1.0);
    BinaryWriter out;
    Saver saver(out);
    stopped.archive(saver);
    BinaryReader in(out.bytes(), "tracer checkpoint");
    Loader loader(in);
    resumed.archive(loader);
    for (int s = 0; s < 100; ++s) straight.step(1.0);
    for (int s = 0; s < 40; ++s) resumed.step(1.0);
    EXPECT_EQ(resumed.time(), straight.time());
    EXPECT_TRUE(test::kept_fields_identical(resumed.particles().fluid, straight.particles().fluid, test::Pairing::by_index));

    const SolverConfig c = config();
    Simulation<2> plain(c, dam(c, {}), Domain<2>{});
    BinaryWriter plain_out;
    Saver plain_saver(plain_out);
    plain.archive(plain_saver);
    BinaryReader plain_in(plain_out.bytes(), "plain checkpoint");
    Loader plain_loader(plain_in);
    Simulation<2> with_tracer = tracer_run(kappa, false);
    try {
        with_tracer.archive(plain_loader);
        ADD_FAILURE() << "a checkpoint without the tracer was loaded into a run with it";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("particle group 'fluid'"), std::string::npos) << m;
        EXPECT_NE(m.find("tracer"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace sphcast
