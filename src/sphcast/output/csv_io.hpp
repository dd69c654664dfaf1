#pragma once
// A CsvTable's rows in a checkpoint; the columns come from the case, so only rows are kept.
#include "sphcast/output/binary_stream.hpp"
#include "sphcast/output/csv.hpp"

namespace sphcast {

inline void save_csv_rows(BinaryWriter& out, const CsvTable& table) {
    out.pod(std::uint64_t(table.rows().size()));
    for (const auto& row : table.rows()) out.vec(row);
}

// Appends the saved rows; a row of the wrong width means the checkpoint is not this table's.
inline void load_csv_rows(BinaryReader& in, CsvTable& table) {
    const std::uint64_t n = in.count(sizeof(std::uint64_t));
    for (std::uint64_t r = 0; r < n; ++r) {
        const auto row = in.vec<double>();
        if (row.size() != table.columns().size()) in.fail("a table row of " + std::to_string(row.size()) + " columns");
        table.add_row(row);
    }
}

}  // namespace sphcast
