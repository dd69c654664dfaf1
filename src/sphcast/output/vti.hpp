#pragma once
// The occupancy grid as a VTK XML ImageData file (.vti), so ParaView shows the fill-time
// map and the air pockets over the cavity. Arrays go in one raw <AppendedData> block like
// the .vtu snapshots.
#include <filesystem>
#include <string>
#include <vector>

#include "sphcast/analysis/occupancy.hpp"

namespace sphcast {

// A further Float64 array of CellData, one value per cell (a thermal run's temperature at fill).
struct CellField {
    std::string name;
    std::vector<double> values;
};

// CellData: cavity (UInt8, 1 for cavity cells), metal (UInt8, 1 where metal is now) and
// fill_time (Float64 seconds; -1 for cells that never filled and for cells outside the
// cavity, so a threshold filter at 0 hides them), then the `extra` arrays. FieldData: TimeValue.
// In 2D the image is one cell thick in z, centred on z = 0 where the particles lie.
template <int D>
std::string vti_document(const OccupancyGrid<D>& grid, double time, const std::vector<CellField>& extra = {});

// vti_document written with write_file_atomic.
template <int D>
void write_vti(const std::filesystem::path& path, const OccupancyGrid<D>& grid, double time,
               const std::vector<CellField>& extra = {});

}  // namespace sphcast
