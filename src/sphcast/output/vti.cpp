#include "sphcast/output/vti.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/number_text.hpp"
#include "sphcast/output/vtk_appended.hpp"

namespace sphcast {
namespace {

constexpr double vtk_never = -1;

// Origin and cell counts padded to 3D: a 2D grid becomes one cell from -size/2 to size/2 in z.
template <int D>
std::array<double, 3> origin_3d(const GridLayout<D>& g) {
    std::array<double, 3> o{0, 0, -0.5 * g.size};
    for (int a = 0; a < D; ++a) o[a] = g.origin[a];
    return o;
}

template <int D>
std::array<int, 3> counts_3d(const GridLayout<D>& g) {
    std::array<int, 3> n{1, 1, 1};
    for (int a = 0; a < D; ++a) n[a] = g.counts[a];
    return n;
}

template <typename T, std::size_t N>
std::string joined(const std::array<T, N>& v) {
    std::string s;
    for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) s += ' ';
        s += shortest_text(double(v[i]));
    }
    return s;
}

// Point extents "0 nx 0 ny 0 nz": VTK counts the points of the image, one more than cells.
std::string extent(const std::array<int, 3>& n) {
    return "0 " + std::to_string(n[0]) + " 0 " + std::to_string(n[1]) + " 0 " + std::to_string(n[2]);
}

template <int D>
std::vector<double> fill_times_for_vtk(const OccupancyGrid<D>& grid) {
    std::vector<double> t(grid.cell_count(), vtk_never);
    for (std::size_t c = 0; c < t.size(); ++c)
        if (grid.cavity(c) && grid.fill_time(c) != never_filled) t[c] = grid.fill_time(c);
    return t;
}

}  // namespace

template <int D>
std::string vti_document(const OccupancyGrid<D>& grid, double time, const std::vector<CellField>& extra) {
    const GridLayout<D>& g = grid.layout();
    const std::string whole = extent(counts_3d(g));
    AppendedData data;

    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "<ImageData WholeExtent=\"" + whole + "\" Origin=\"" + joined(origin_3d(g)) + "\" Spacing=\"" +
        joined(std::array<double, 3>{g.size, g.size, g.size}) + "\">\n<FieldData>\n";
    xml += data.array("TimeValue", 1, std::vector<double>{time});
    xml += "</FieldData>\n<Piece Extent=\"" + whole + "\">\n<PointData>\n</PointData>\n";
    xml += "<CellData Scalars=\"fill_time\">\n";
    xml += data.array("cavity", 1, grid.cavity_flags());
    xml += data.array("metal", 1, grid.metal_flags());
    xml += data.array("fill_time", 1, fill_times_for_vtk(grid));
    for (const CellField& f : extra) xml += data.array(f.name.c_str(), 1, f.values);
    xml += "</CellData>\n</Piece>\n</ImageData>\n<AppendedData encoding=\"raw\">\n_";
    xml += data.bytes();
    xml += "\n</AppendedData>\n</VTKFile>\n";
    return xml;
}

template <int D>
void write_vti(const std::filesystem::path& path, const OccupancyGrid<D>& grid, double time, const std::vector<CellField>& extra) {
    write_file_atomic(path, vti_document(grid, time, extra));
}

template std::string vti_document<2>(const OccupancyGrid<2>&, double, const std::vector<CellField>&);
template std::string vti_document<3>(const OccupancyGrid<3>&, double, const std::vector<CellField>&);
template void write_vti<2>(const std::filesystem::path&, const OccupancyGrid<2>&, double, const std::vector<CellField>&);
template void write_vti<3>(const std::filesystem::path&, const OccupancyGrid<3>&, double, const std::vector<CellField>&);

}  // namespace sphcast
