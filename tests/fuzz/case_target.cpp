#include "case_target.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "mutator.hpp"
#include "sphcast/case/reader.hpp"
#include "sphcast/case/schema.hpp"

namespace sphcast::fuzz {
namespace {

namespace fs = std::filesystem;

// Values that sit on the reader's edges: non-finite and huge numbers, wrong YAML types,
// integers beyond int, every choice-like word the schema uses.
const std::vector<std::string> values = {
    "0", "-1", "1", "2", "3", "1e308", "-1e308", "1e999", "1e-320", ".nan", ".inf", "-.inf", "~", "null", "",
    "[]", "{}", "[1, 2]", "[1, 2, 3]", "[0, 0, 0, 0]", "[.nan, 1]", "true", "no", "0x1F", "2147483648",
    "-2147483649", "'text'", "\"\\u0000\"", "geometry", "segment", "rectangle", "circle", "pressure", "[[1]]",
    "{a: 1}", "&a [1, 2]", "*a", "!!binary aGVsbG8=", "|\n  x", "1.0e-3", "[x, y]", "[x, y, z]", "free_slip",
    "geometry/s_channel_2d.dxf", "../../../../../../etc/passwd", std::string(300, 'a'), "[0.1, 0.05, 0.01]"};

const std::vector<std::string> punctuation = {
    ":", ": ", "- ", "-", "[", "]", "{", "}", ",", "#", "&a ", "*a", "!!str ", "!", "'", "\"", "|", ">", "\n",
    "  ", "\t", "? ", "~", "---\n", "...\n", "%YAML 1.2\n", "<<: ", "\\", "\xff", "\xc3", "\r", std::string(1, '\0'),
    "\n  ", "\n-", "[[[[[[[[[[[[", "{{{{{{{{", "1e999", ".nan"};

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// "key: value" lines: the value starts after the first ": " (comments stay with it).
std::size_t value_start(const std::string& line) {
    const auto colon = line.find(": ");
    return colon == std::string::npos ? std::string::npos : colon + 2;
}

void swap_values(Mutator& m, std::string& text) {
    auto lines = split_lines(text);
    std::vector<std::size_t> with_value;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (value_start(lines[i]) != std::string::npos) with_value.push_back(i);
    if (with_value.size() < 2) return;
    std::string& a = lines[m.pick(with_value)];
    std::string& b = lines[m.pick(with_value)];
    const std::string va = a.substr(value_start(a)), vb = b.substr(value_start(b));
    a = a.substr(0, value_start(a)) + vb;
    b = b.substr(0, value_start(b)) + va;
    text = join_lines(lines);
}

void replace_value(Mutator& m, std::string& text) {
    auto lines = split_lines(text);
    std::string& line = lines[m.below(lines.size())];
    if (value_start(line) == std::string::npos) return;
    line = line.substr(0, value_start(line)) + m.pick(values);
    text = join_lines(lines);
}

std::vector<std::string> key_names() {
    std::vector<std::string> keys;
    for (const CaseKey& key : case_keys()) keys.emplace_back(key.path);
    keys.insert(keys.end(), {"fluid", "time", "geometry", "no.such.key", "", "geometry.fluid_boxes[0].min"});
    return keys;
}

std::string random_override(Mutator& m, const std::vector<std::string>& keys) {
    switch (m.below(10)) {
        case 0: return m.pick(keys);  // no '='
        case 1: return "=" + m.pick(values);
        default: return m.pick(keys) + "=" + m.pick(values);
    }
}

void edit_case(Mutator& m, std::string& text) {
    switch (m.below(6)) {
        case 0: swap_values(m, text); break;
        case 1: case 2: replace_value(m, text); break;
        default: m.edit(text, punctuation); break;
    }
}

}  // namespace

std::vector<CaseFile> shipped_cases(const fs::path& source_dir) {
    std::vector<CaseFile> out;
    for (const auto& entry : fs::directory_iterator(source_dir / "cases"))
        if (entry.path().extension() == ".yaml") out.push_back({entry.path().string(), read_text(entry.path())});
    std::sort(out.begin(), out.end(), [](const CaseFile& a, const CaseFile& b) { return a.label < b.label; });
    return out;
}

Verdict fuzz_case_reader(const std::vector<CaseFile>& corpus, std::uint64_t seed) {
    Mutator m(seed);
    const CaseFile& base = m.pick(corpus);
    std::string text = base.text;
    if (m.chance(0.05)) text = m.garbage(400, punctuation);
    else
        for (std::size_t n = 1 + m.below(4); n-- > 0;) edit_case(m, text);
    std::vector<std::string> overrides;
    if (m.chance(0.3)) {
        const auto keys = key_names();
        for (std::size_t n = 1 + m.below(3); n-- > 0;) overrides.push_back(random_override(m, keys));
    }
    std::string input = text;
    for (const auto& o : overrides) input += "\n# --set " + o;
    // Errors in an override point at the command line ("--set ..."), not at the file.
    std::vector<std::string> names{base.label};
    if (!overrides.empty()) names.push_back("--set ");
    return {input, contract_violation([&] { read_case_text(text, base.label, overrides); }, names)};
}

}  // namespace sphcast::fuzz
