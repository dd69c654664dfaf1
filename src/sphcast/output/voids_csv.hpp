#pragma once
// Air-pocket history as CSV: one row per pocket per output time, so a spreadsheet or a
// plotting script can follow a pocket's size and whether it stays trapped.
// Columns: time, id, measure, x, y (, z), cells, metal_fraction, vented (0/1).
// measure is an area in 2D and a volume in 3D; x, y, z is the centroid.
#include <filesystem>
#include <vector>

#include "sphcast/analysis/voids.hpp"
#include "sphcast/output/csv.hpp"

namespace sphcast {

// An empty table with the void columns for dimension D.
template <int D>
CsvTable voids_table();

// Appends one row per void at `time`; ids restart at 0 every time, so an id names a
// pocket within one output time only. Throws std::invalid_argument unless the table has
// the columns of voids_table<D>().
template <int D>
void add_void_rows(CsvTable& table, double time, const std::vector<Void<D>>& voids);

// The history so far, rewritten whole (atomically) at each output time.
inline void write_voids_csv(const std::filesystem::path& path, const CsvTable& table) { table.write(path); }

// A one-time table: the voids at `time` only.
template <int D>
void write_voids_csv(const std::filesystem::path& path, double time, const std::vector<Void<D>>& voids);

}  // namespace sphcast
