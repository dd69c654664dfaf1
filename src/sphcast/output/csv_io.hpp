#pragma once
// A CsvTable's rows in a checkpoint; the columns come from the case, so only rows are kept.
#include "sphcast/core/archive.hpp"
#include "sphcast/output/csv.hpp"

namespace sphcast {

// Saves the rows, or appends the saved ones; a row of the wrong width means the checkpoint
// is not this table's.
template <class A>
void archive_rows(A& a, CsvTable& table) {
    std::vector<std::vector<double>> rows;
    if constexpr (!A::loading) rows = table.rows();
    a(rows);
    if constexpr (A::loading)
        for (const auto& row : rows) {
            if (row.size() != table.columns().size()) a.fail("a table row of " + std::to_string(row.size()) + " columns");
            table.add_row(row);
        }
}

}  // namespace sphcast
