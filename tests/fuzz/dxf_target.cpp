#include "dxf_target.hpp"

#include <fstream>
#include <vector>

#include "mutator.hpp"
#include "sphcast/geometry/dxf.hpp"

namespace sphcast::fuzz {
namespace {

const std::vector<std::string> codes = {"0",  "2",  "5",  "8",  "9",  "10", "20", "30",  "11",  "21",  "31",  "12",
                                        "22", "40", "41", "42", "50", "51", "62", "66",  "70",  "71",  "72",  "73",
                                        "74", "76", "90", "91", "92", "93", "210", "230", "999", "1001", "1040", "-1",
                                        "4294967306", "abc", ""};

const std::vector<std::string> values = {
    "0", "1", "-1", "2", "3", "4", "8", "1e300", "-1e300", "1e-300", "1e308", "1e999", "nan", "inf", "-0", "", "0.5",
    "-0.5", "1000000", "2147483647", "-2147483648", "99999999", "1e6", "1e12", "1e15", "360", "-360", "720",
    "6.283185307179586", "3.14159", "LINE", "ARC", "CIRCLE", "ELLIPSE", "SPLINE", "LWPOLYLINE", "POLYLINE", "VERTEX",
    "SEQEND", "INSERT", "LEADER", "HATCH", "SECTION", "ENDSEC", "ENTITIES", "EOF", "BLOCK", "ENDBLK", "WALL", "INLET",
    "$INSUNITS"};

// Entities the S-channel lacks, so their code paths get fuzzed too (drawing units: mm).
const std::vector<std::string> templates = {
    "0\nCIRCLE\n8\nWALL\n10\n50\n20\n40\n40\n5\n",
    "0\nELLIPSE\n8\nWALL\n10\n50\n20\n40\n11\n10\n21\n0\n40\n0.5\n41\n0\n42\n6.283185307\n",
    "0\nLWPOLYLINE\n8\nWALL\n90\n3\n70\n1\n10\n0\n20\n0\n42\n0.5\n10\n10\n20\n0\n10\n10\n20\n10\n",
    "0\nPOLYLINE\n8\nWALL\n66\n1\n70\n1\n0\nVERTEX\n8\nWALL\n10\n0\n20\n0\n42\n1\n0\nVERTEX\n8\nWALL\n10\n5\n20\n0\n0\nSEQEND\n",
    "0\nSPLINE\n8\nWALL\n70\n8\n71\n3\n72\n8\n73\n4\n40\n0\n40\n0\n40\n0\n40\n0\n40\n1\n40\n1\n40\n1\n40\n1\n"
    "10\n0\n20\n0\n10\n10\n20\n20\n10\n20\n20\n-20\n10\n30\n20\n0\n",
    "0\nSPLINE\n8\nWALL\n71\n3\n74\n3\n11\n0\n21\n0\n11\n10\n21\n5\n11\n20\n21\n0\n12\n1\n22\n0\n",
    "0\nINSERT\n8\nWALL\n2\nB\n10\n0\n20\n0\n",
    "0\nLEADER\n8\nWALL\n76\n2\n10\n0\n20\n0\n10\n5\n20\n5\n",
    "0\nLINE\n8\nINLET\n10\n0\n20\n0\n11\n0\n21\n10\n",
    "0\nHATCH\n8\nWALL\n91\n1\n92\n2\n72\n1\n73\n1\n93\n2\n10\n0\n20\n0\n42\n0.5\n10\n5\n20\n5\n",
    "0\nBLOCK\n2\nB\n0\nLINE\n8\nWALL\n10\n0\n20\n0\n11\n1\n21\n1\n0\nENDBLK\n"};

const std::vector<std::string> byte_tokens = {"\n", "\r\n", "0\n", " ", "\t", std::string(1, '\0'), "-", ".", "e",
                                              "9", std::string(1100, '7')};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Line indices (even: group codes) where an entity starts.
std::vector<std::size_t> entity_starts(const std::vector<std::string>& lines) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i + 1 < lines.size(); i += 2)
        if (trim(lines[i]) == "0") out.push_back(i);
    return out;
}

void insert_template(Mutator& m, std::vector<std::string>& lines) {
    const auto starts = entity_starts(lines);
    const std::size_t at = starts.empty() ? 0 : m.pick(starts);
    auto add = split_lines(m.pick(templates));
    add.pop_back();  // the template's final newline
    lines.insert(lines.begin() + long(at), add.begin(), add.end());
}

void edit_groups(Mutator& m, std::vector<std::string>& lines) {
    if (lines.size() < 2) return;
    const std::size_t pair = 2 * m.below(lines.size() / 2);
    switch (m.below(9)) {
        case 0: lines[pair] = m.pick(codes); break;
        case 1: case 2: case 3: lines[pair + 1] = m.pick(values); break;
        case 4: lines.erase(lines.begin() + long(pair), lines.begin() + long(pair) + 2); break;
        case 5: {
            const std::vector<std::string> copy{lines[pair], lines[pair + 1]};
            lines.insert(lines.begin() + long(m.below(lines.size() / 2) * 2), copy.begin(), copy.end());
            break;
        }
        case 6: std::swap(lines[m.below(lines.size())], lines[m.below(lines.size())]); break;
        case 7: lines.erase(lines.begin() + long(m.below(lines.size()))); break;
        default: insert_template(m, lines); break;
    }
}

DxfOptions random_options(Mutator& m) {
    DxfOptions o;
    if (m.chance(0.2)) o.wall_layer = "*";
    if (m.chance(0.1)) o.inlet = std::array<Vec2d, 2>{Vec2d{{-20, 0}}, Vec2d{{-20, 12}}};
    if (m.chance(0.1)) o.scale = m.chance(0.5) ? 1.0 : 1e-9;
    return o;
}

}  // namespace

std::string trimmed_dxf(const std::string& dxf) {
    const auto lines = split_lines(dxf);
    std::vector<std::string> out = {"0", "SECTION", "2", "HEADER", "9", "$INSUNITS", "70", "4", "0", "ENDSEC"};
    bool inside = false;
    for (std::size_t i = 0; i + 1 < lines.size(); i += 2) {
        const std::string code = trim(lines[i]), value = trim(lines[i + 1]);
        if (code == "2" && value == "ENTITIES") {
            inside = true;
            out.insert(out.end(), {"0", "SECTION"});
        }
        if (!inside) continue;
        out.insert(out.end(), {code, value});
        if (code == "0" && value == "ENDSEC") break;
    }
    out.insert(out.end(), {"0", "EOF", ""});
    return join_lines(out);
}

Verdict fuzz_dxf_reader(const std::string& base, const std::filesystem::path& scratch, std::uint64_t seed) {
    Mutator m(seed);
    auto lines = split_lines(base);
    for (std::size_t n = 1 + m.below(4); n-- > 0;) edit_groups(m, lines);
    std::string text = join_lines(lines);
    if (m.chance(0.15)) m.edit(text, byte_tokens);
    std::ofstream(scratch, std::ios::binary | std::ios::trunc) << text;
    const DxfOptions options = random_options(m);
    return {text, contract_violation([&] { read_dxf_outline(scratch, options); }, {scratch.string()})};
}

}  // namespace sphcast::fuzz
