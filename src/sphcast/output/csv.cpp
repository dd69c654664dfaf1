#include "sphcast/output/csv.hpp"

#include <cerrno>
#include <cmath>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "sphcast/core/error.hpp"
#include "sphcast/output/atomic_file.hpp"

namespace sphcast {

namespace {

template <typename T, typename Format>
std::string joined_line(const std::vector<T>& items, Format format) {
    std::string line;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) line += ',';
        line += format(items[i]);
    }
    line += '\n';
    return line;
}

std::string number_text(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
}

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> fields(1);
    for (char c : line) {
        if (c == ',') fields.emplace_back();
        else fields.back() += c;
    }
    return fields;
}

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

[[noreturn]] void bad_input(const std::filesystem::path& path, std::size_t line, const std::string& why) {
    throw InputError(path.string() + ":" + std::to_string(line) + ": " + why);
}

double parse_number(const std::string& field, const std::filesystem::path& path, std::size_t line) {
    const std::string s = trimmed(field);
    double x = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
        bad_input(path, line, "bad number '" + s + "'");
    return x;
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
    for (const std::string& c : columns_)
        if (c.find_first_of(",\"\r\n") != std::string::npos)
            throw std::invalid_argument("csv column name '" + c + "' needs quoting, which CsvTable does not do");
}

void CsvTable::add_row(const std::vector<double>& values) {
    if (values.size() != columns_.size())
        throw std::invalid_argument("csv row has " + std::to_string(values.size()) + " values for " +
                                    std::to_string(columns_.size()) + " columns");
    rows_.push_back(values);
}

std::string CsvTable::text() const {
    std::string out = joined_line(columns_, [](const std::string& c) { return c; });
    for (const auto& row : rows_)
        out += joined_line(row, [this](double x) { return blank_nan_ && std::isnan(x) ? std::string() : number_text(x); });
    return out;
}

void CsvTable::write(const std::filesystem::path& path) const {
    write_file_atomic(path, text());
}

std::vector<std::vector<double>> read_csv_numbers(const std::filesystem::path& path,
                                                  std::vector<std::string>* header) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read '" + path.string() + "': " + std::strerror(errno));
    std::string line;
    if (!std::getline(in, line)) bad_input(path, 1, "missing header line");
    std::vector<std::string> names = split_fields(line);
    for (std::string& name : names) name = trimmed(name);

    std::vector<std::vector<double>> rows;
    for (std::size_t number = 2; std::getline(in, line); ++number) {
        if (trimmed(line).empty()) continue;
        const std::vector<std::string> fields = split_fields(line);
        if (fields.size() != names.size())
            bad_input(path, number, std::to_string(fields.size()) + " fields, header has " +
                                        std::to_string(names.size()));
        std::vector<double>& row = rows.emplace_back();
        for (const std::string& f : fields) row.push_back(parse_number(f, path, number));
    }
    if (header) *header = std::move(names);
    return rows;
}

}  // namespace sphcast
