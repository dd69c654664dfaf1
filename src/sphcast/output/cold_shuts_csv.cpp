#include "sphcast/output/cold_shuts_csv.hpp"

#include <string>

#include "sphcast/output/csv.hpp"

namespace sphcast {

template <int D>
void write_cold_shuts_csv(const std::filesystem::path& path, const std::vector<FrontMeeting<D>>& meetings, double liquidus) {
    std::vector<std::string> columns{"time", "x", "y"};
    if constexpr (D == 3) columns.push_back("z");
    for (const char* c : {"cells", "front_a_temperature", "front_b_temperature", "colder_front_temperature", "below_liquidus"})
        columns.push_back(c);
    CsvTable table(std::move(columns));
    for (const FrontMeeting<D>& m : meetings) {
        std::vector<double> row{m.time};
        for (int a = 0; a < D; ++a) row.push_back(m.centroid[a]);
        for (double v : {double(m.cells), m.front_a, m.front_b, m.colder(), m.colder() < liquidus ? 1.0 : 0.0}) row.push_back(v);
        table.add_row(row);
    }
    table.write(path);
}

template void write_cold_shuts_csv<2>(const std::filesystem::path&, const std::vector<FrontMeeting<2>>&, double);
template void write_cold_shuts_csv<3>(const std::filesystem::path&, const std::vector<FrontMeeting<3>>&, double);

}  // namespace sphcast
