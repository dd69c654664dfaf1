#include "targets.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "case_target.hpp"
#include "dxf_target.hpp"
#include "stl_target.hpp"

namespace sphcast::fuzz {
namespace {

std::string read_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

std::vector<NamedTarget> shipped_targets(const std::filesystem::path& source_dir,
                                         const std::filesystem::path& scratch_dir) {
    const auto geometry = source_dir / "cases/geometry";
    auto cases = std::make_shared<const std::vector<CaseFile>>(shipped_cases(source_dir));
    auto dxf = std::make_shared<const std::string>(trimmed_dxf(read_bytes(geometry / "s_channel_2d.dxf")));
    // The cubes twice each: small files give the most cases per second.
    auto stl = std::make_shared<const std::vector<std::string>>(std::vector<std::string>{
        ascii_cube(), ascii_cube(), binary_cube(), binary_cube(), read_bytes(geometry / "die_model1.stl")});
    const auto dxf_file = scratch_dir / "fuzz.dxf", stl_file = scratch_dir / "fuzz.stl";
    return {{"case", ".yaml", [cases](std::uint64_t s) { return fuzz_case_reader(*cases, s); }},
            {"dxf", ".dxf", [dxf, dxf_file](std::uint64_t s) { return fuzz_dxf_reader(*dxf, dxf_file, s); }},
            {"stl", ".stl", [stl, stl_file](std::uint64_t s) { return fuzz_stl_reader(*stl, stl_file, s); }}};
}

}  // namespace sphcast::fuzz
