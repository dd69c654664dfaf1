#pragma once
// The paper's Fig. 5: the S-channel run four times, (a) without artificial viscosity and
// MLS, (b) artificial viscosity only, (c) MLS only, (d) both, up to just after the front hits
// the far wall of the lower curved region. Writes a 2 x 2 pressure picture (fig5_pressure.png)
// and a table (fig5.csv) of pressure noise, energy drift, density deviation and splashing.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sphcast/case/case.hpp"

namespace sphcast {

struct Fig5Variant {
    std::string label;        // "(a) no AV, no MLS", ...
    bool artificial_viscosity = false;
    bool mls = false;
    std::string status = "ok";  // or what stopped it
    double end_time = 0;
    double pressure_noise = 0;       // RMS [Pa], analysis/pressure_noise.hpp
    double noise_ratio = 0;          // over the gate's dynamic pressure rho u^2 / 2
    double energy_drift = 0;         // (E - E_in) / E_in: E kinetic + potential of the fluid,
                                     // E_in what the inlet brought in
    double max_density_deviation = 0;
    std::size_t splashed = 0;        // fluid particles with no fluid neighbour within 1.5 dp
    std::size_t fluid_particles = 0;
};

struct Fig5Result {
    double hit_time = 0;  // when the front reached the far wall in variant (d)
    std::vector<Fig5Variant> variants;
    std::string verdict;  // whether the paper's ranking (a) noisiest ... (d) smoothest holds
};

// `after_hit` is how long each variant runs on past the hit (the paper shows the field just
// after it). The far wall is the drawing's largest x.
Fig5Result run_fig5_study(const Case& c, const std::filesystem::path& out_dir, double after_hit,
                          const std::function<void(const std::string&)>& progress);

std::string fig5_table(const Fig5Result& r);

}  // namespace sphcast
