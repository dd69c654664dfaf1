#pragma once
// Where fronts of metal met (analysis/thermal_map.hpp) as CSV, one row per meeting:
// time, x, y (, z), cells, front_a_temperature, front_b_temperature, colder_front_temperature,
// below_liquidus (0/1: the colder front had begun to freeze, a cold-shut risk).
#include <filesystem>
#include <vector>

#include "sphcast/analysis/thermal_map.hpp"

namespace sphcast {

template <int D>
void write_cold_shuts_csv(const std::filesystem::path& path, const std::vector<FrontMeeting<D>>& meetings, double liquidus);

}  // namespace sphcast
