#include "sphcast/output/voids_csv.hpp"

#include <stdexcept>
#include <string>

namespace sphcast {

template <int D>
CsvTable voids_table() {
    std::vector<std::string> columns{"time", "id", "measure", "x", "y"};
    if constexpr (D == 3) columns.push_back("z");
    for (const char* c : {"cells", "metal_fraction", "vented"}) columns.push_back(c);
    return CsvTable(std::move(columns));
}

template <int D>
void add_void_rows(CsvTable& table, double time, const std::vector<Void<D>>& voids) {
    // A 2D table given 3D voids would shift every column after the centroid.
    if (table.columns() != voids_table<D>().columns())
        throw std::invalid_argument("add_void_rows: table does not have the " + std::to_string(D) + "D void columns");
    for (const Void<D>& v : voids) {
        std::vector<double> row{time, double(v.id), v.measure};
        for (int a = 0; a < D; ++a) row.push_back(v.centroid[a]);
        row.push_back(double(v.cells));
        row.push_back(v.metal_fraction);
        row.push_back(v.vented ? 1.0 : 0.0);
        table.add_row(row);
    }
}

template <int D>
void write_voids_csv(const std::filesystem::path& path, double time, const std::vector<Void<D>>& voids) {
    CsvTable table = voids_table<D>();
    add_void_rows(table, time, voids);
    table.write(path);
}

template CsvTable voids_table<2>();
template CsvTable voids_table<3>();
template void add_void_rows<2>(CsvTable&, double, const std::vector<Void<2>>&);
template void add_void_rows<3>(CsvTable&, double, const std::vector<Void<3>>&);
template void write_voids_csv<2>(const std::filesystem::path&, double, const std::vector<Void<2>>&);
template void write_voids_csv<3>(const std::filesystem::path&, double, const std::vector<Void<3>>&);

}  // namespace sphcast
