#pragma once
// Numeric time-series tables (one header line, comma separated, one row per sample).
#include <filesystem>
#include <string>
#include <vector>

namespace sphcast {

class CsvTable {
public:
    // Column names may not contain ',', '"' or line breaks (std::invalid_argument).
    explicit CsvTable(std::vector<std::string> columns);

    // Writes NaN as an empty field (a value that does not exist), not as "nan".
    void write_nan_as_empty() { blank_nan_ = true; }

    // Throws std::invalid_argument unless values has one entry per column.
    void add_row(const std::vector<double>& values);

    const std::vector<std::string>& columns() const { return columns_; }
    const std::vector<std::vector<double>>& rows() const { return rows_; }

    // Numbers as %.10g: ample for plots and diagnostics, and exact for values that came
    // from the single-precision particle fields only up to float rounding anyway.
    std::string text() const;
    void write(const std::filesystem::path& path) const;  // atomic

private:
    std::vector<std::string> columns_;
    std::vector<std::vector<double>> rows_;
    bool blank_nan_ = false;
};

// Reads a numeric CSV with one header line; blank lines are skipped, "nan" and "inf" accepted.
// Throws InputError naming the file and line for an unreadable file, a bad number or a
// row whose field count differs from the header's.
std::vector<std::vector<double>> read_csv_numbers(const std::filesystem::path& path,
                                                  std::vector<std::string>* header = nullptr);

}  // namespace sphcast
