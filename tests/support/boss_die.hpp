#pragma once
// A die the project does not ship, so that nothing is tuned to the two paper dies: a
// 40 x 20 x 10 mm block with a cylinder of radius 6 mm, 8 mm high, standing on it, written
// as STEP by gmsh's OpenCASCADE kernel.
#include <gmsh.h>

#include <filesystem>
#include <utility>
#include <vector>

#include "sphcast/geometry/gmsh_session.hpp"

namespace sphcast::test {

inline std::filesystem::path boss_die_step() {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sphcast_boss_die";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / "boss_die.step";
    GmshSession session;
    gmsh::model::add("boss_die");
    const int block = gmsh::model::occ::addBox(0, 0, 0, 40, 20, 10);
    const int boss = gmsh::model::occ::addCylinder(28, 10, 10, 0, 0, 8, 6);
    std::vector<std::pair<int, int>> out;
    std::vector<std::vector<std::pair<int, int>>> map;
    gmsh::model::occ::fuse({{3, block}}, {{3, boss}}, out, map);
    gmsh::model::occ::synchronize();
    gmsh::write(file.string());
    return file;
}

}  // namespace sphcast::test
