#include "sphcast/case/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sphcast/case/schema.hpp"
#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

namespace fs = std::filesystem;
using Vec3 = std::array<double, 3>;
using Numbers = std::vector<double>;

const char* const docs_pointer = "All keys are listed in docs/case-format.md.";

std::string location(const std::string& file, const YAML::Mark& mark) {
    if (mark.is_null()) return file;
    return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// A node as one line of text, for "(got ...)".
std::string shown(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsScalar()) return node.Scalar().empty() ? "\"\"" : node.Scalar();
    YAML::Emitter out;
    out.SetSeqFormat(YAML::Flow);
    out.SetMapFormat(YAML::Flow);
    out << node;
    return out.c_str();
}

std::string shown(const Vec3& v, int dimension) {
    std::string out = "[";
    for (int a = 0; a < dimension; ++a) out += (a ? ", " : "") + format_number(v[a]);
    return out + "]";
}

[[noreturn]] void fail(const std::string& where, std::string_view path, const std::string& problem,
                       const std::string& fix) {
    throw InputError(where + ": key '" + std::string(path) + "': " + problem + ". " + fix);
}

// How to write the key right: a valid line and what the key means.
std::string hint(const CaseKey& key) {
    const std::string unit = key.unit.empty() ? "" : " [" + std::string(key.unit) + "]";
    return "Write e.g. '" + std::string(leaf_name(key.path)) + ": " +
           std::string(example_for(key)) + "'" + unit + ". " + std::string(key.doc);
}

[[noreturn]] void fail_missing(const CaseKey& key, const std::string& path,
                               const std::string& where) {
    const auto dot = path.rfind('.');
    const std::string line =
        std::string(leaf_name(key.path)) + ": " + std::string(example_for(key));
    const std::string place =
        dot == std::string::npos ? "at the top level" : "inside '" + path.substr(0, dot) + "'";
    fail(where, path, "missing; it is required",
         "Add the line '" + line + "' " + place + ". " + std::string(key.doc));
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row.back();
}

// The candidate closest by edit distance, except that one the word abbreviates comes first.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
    const auto score = [&](std::string_view candidate) {
        return candidate.starts_with(word) ? 0 : edit_distance(word, candidate);
    };
    const auto closer = [&](const auto& x, const auto& y) { return score(x) < score(y); };
    return *std::min_element(candidates.begin(), candidates.end(), closer);
}

bool is_section(std::string_view path) {
    const std::string prefix = std::string(path) + ".";
    return std::any_of(case_keys().begin(), case_keys().end(), [&](const CaseKey& key) {
        return !is_item_key(key) && key.path.starts_with(prefix);
    });
}

// "a.b.c" -> {"a", "a.b"}
std::vector<std::string> sections_of(std::string_view path) {
    std::vector<std::string> out;
    for (auto dot = path.find('.'); dot != std::string_view::npos; dot = path.find('.', dot + 1))
        out.emplace_back(path.substr(0, dot));
    return out;
}

// Keys outside list items, and (for keys met in the file) the sections holding them.
std::vector<std::string> top_level_names(bool with_sections) {
    std::vector<std::string> names;
    for (const auto& key : case_keys()) {
        if (is_item_key(key)) continue;
        names.emplace_back(key.path);
        if (!with_sections) continue;
        for (auto& section : sections_of(key.path)) names.push_back(std::move(section));
    }
    return names;
}

std::vector<std::string> item_names(const CaseKey& list) {
    std::vector<std::string> names;
    for (const CaseKey* key : item_keys(list)) names.emplace_back(leaf_name(key->path));
    return names;
}

// "{min: [0, 0], max: [1, 1]}": the required keys of a list's items.
std::string item_example(const CaseKey& list) {
    std::string out;
    for (const CaseKey* key : item_keys(list))
        if (key->required)
            out += (out.empty() ? "{" : ", ") + std::string(leaf_name(key->path)) + ": " +
                   std::string(example_for(*key));
    return out + "}";
}

// A key of `section`, to show how its keys are written.
std::string first_key_in(const std::string& section) {
    for (const auto& key : case_keys())
        if (key.path.starts_with(section + ".")) return std::string(key.path);
    return section;
}

[[noreturn]] void fail_unknown(const std::string& where, const std::string& path,
                               const std::string& name,
                               const std::vector<std::string>& candidates) {
    fail(where, path, "unknown key",
         "Did you mean '" + nearest(name, candidates) + "'? " + docs_pointer);
}

// A null value's mark points past it, so blame its key instead.
std::string value_where(const std::string& file,
                        const std::pair<YAML::Node, YAML::Node>& entry) {
    return location(file, (entry.second.IsNull() ? entry.first : entry.second).Mark());
}

// A value being converted, with what its messages need.
struct Value {
    const CaseKey& key;
    std::string path;  // as the user sees it: geometry.fluid_boxes[0].min
    YAML::Node node;
    std::string where;
    std::string file;  // empty unless the value is in the case file, whose marks then apply

    std::string at(const YAML::Node& part) const {
        return file.empty() || part.is(node) ? where : location(file, part.Mark());
    }
    [[noreturn]] void fail(const std::string& problem, const YAML::Node& part) const {
        sphcast::fail(at(part), path, problem + " (got " + shown(part) + ")", hint(key));
    }
};

double to_number(const Value& v, const YAML::Node& n) {
    double x = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, x)) v.fail("expected a number", n);
    if (!std::isfinite(x)) v.fail("expected a finite number", n);
    return x;
}

int to_integer(const Value& v, const YAML::Node& n) {
    int x = 0;
    if (!n.IsScalar() || !YAML::convert<int>::decode(n, x)) v.fail("expected an integer", n);
    return x;
}

std::string to_text(const Value& v, const YAML::Node& n) {
    if (!n.IsScalar()) v.fail("expected a string", n);
    return n.Scalar();
}

void check_range(const Value& v, const YAML::Node& n, double x) {
    if (!in_range(v.key, x))
        v.fail(std::string(v.key.min && v.key.max ? "must be in " : "must be ") +
                   describe_range(v.key),
               n);
}

std::vector<YAML::Node> elements(const Value& v) {
    if (!v.node.IsSequence()) v.fail("expected a list in brackets", v.node);
    return {v.node.begin(), v.node.end()};
}

std::size_t to_choice(const Value& v, const YAML::Node& n, int dimension) {
    const std::string text = to_text(v, n);
    const auto allowed = allowed_choices(v.key, dimension);
    const auto it = std::find(allowed.begin(), allowed.end(), text);
    if (it != allowed.end()) return static_cast<std::size_t>(it - allowed.begin());
    std::string list;
    for (auto choice : allowed) list += (list.empty() ? "'" : ", '") + std::string(choice) + "'";
    v.fail("expected one of " + list + (dimension == 2 && v.key.per_axis ? " in 2D" : ""), n);
}

Vec3 to_vector(const Value& v, int dimension) {
    const auto items = elements(v);
    if (items.size() != static_cast<std::size_t>(dimension))
        v.fail("expected " + std::to_string(dimension) + " numbers, one per axis (dimension is " +
                   std::to_string(dimension) + ")",
               v.node);
    Vec3 out{};
    for (int a = 0; a < dimension; ++a) out[a] = to_number(v, items[a]);
    return out;
}

void store_choice(const CaseKey& key, CaseField field, std::size_t index) {
    if (auto* text = std::get_if<std::string*>(&field)) **text = key.choices[index];
    else if (auto* number = std::get_if<int*>(&field)) **number = static_cast<int>(index);
    else *std::get<WallSlip*>(field) = static_cast<WallSlip>(index);
}

void store_choices(CaseField field, const std::vector<std::size_t>& chosen, const CaseKey& key) {
    if (auto* names = std::get_if<std::vector<std::string>*>(&field)) {
        (*names)->clear();
        for (auto index : chosen) (*names)->emplace_back(key.choices[index]);
        return;
    }
    auto& flags = *std::get<std::array<bool, 3>*>(field);
    flags = {};
    for (auto index : chosen) flags[index] = true;
}

std::size_t item_count(CaseField list) {
    return std::visit([](auto* p) -> std::size_t {
        if constexpr (requires { p->front().max; } || requires { p->front().at; }) return p->size();
        else throw std::logic_error("schema: an item_list row must address a list of boxes or probes");
    }, list);
}

void resize_items(CaseField list, std::size_t count) {
    std::visit([count](auto* p) {
        if constexpr (requires { p->front().max; } || requires { p->front().at; }) p->resize(count);
    }, list);
}

int skip_axis(const BoxSpec&) { return -1; }
int skip_axis(const WallPlaneSpec& plane) { return plane.axis; }

// What the file (or a --set) gave for a key.
struct Given {
    YAML::Node node;
    std::string where;
    bool in_file = true;
};

class Reader {
public:
    explicit Reader(std::string label) : label_(std::move(label)) {
        const fs::path dir = fs::path(label_).parent_path();
        base_dir_ = fs::absolute(dir.empty() ? fs::path(".") : dir);
    }

    Case read(const std::string& text, const std::vector<std::string>& overrides) {
        collect_root(parse(text));
        for (const auto& assignment : overrides) apply_override(assignment);
        // The scheme preset first: it picks the defaults of the keys the case leaves out.
        const CaseKey& preset = *find_case_key("numerics.scheme");
        resolve(preset);
        for (const auto& key : case_keys())
            if (!is_item_key(key) && &key != &preset) resolve(key);
        check_relations();
        case_.source_file = label_;
        return case_;
    }

private:
    YAML::Node parse(const std::string& text) const {
        try {
            return YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            throw InputError(location(label_, e.mark) + ": YAML syntax error: " + e.msg +
                             ". Check the indentation, the brackets and the space after each "
                             "':' on this line and the one before.");
        }
    }

    void collect_root(const YAML::Node& root) {
        if (!root.IsDefined() || root.IsNull()) {
            root_where_ = label_;
            return;
        }
        root_where_ = location(label_, root.Mark());
        if (!root.IsMap())
            throw InputError(root_where_ + ": a case file is a map of keys such as "
                             "'dimension: 2' (got " + shown(root) + "). " + docs_pointer);
        collect(root, "");
    }

    void collect(const YAML::Node& map, const std::string& prefix) {
        for (const auto& entry : map) {
            const std::string where = location(label_, entry.first.Mark());
            if (!entry.first.IsScalar())
                throw InputError(where + ": a key must be a plain name (got " +
                                 shown(entry.first) + "). " + docs_pointer);
            const std::string name = entry.first.Scalar();
            const std::string path = prefix.empty() ? name : prefix + "." + name;
            if (given_.contains(path) || sections_.contains(path))
                fail(where, path, "given twice", "Keep one of the two entries.");
            const CaseKey* key = find_case_key(path);
            if (key && !is_item_key(*key)) {
                given_.emplace(path, Given{entry.second, value_where(label_, entry)});
            } else if (is_section(path)) {
                // An empty section is fine: its keys then say they are missing.
                if (!entry.second.IsMap() && !entry.second.IsNull())
                    fail(where, path,
                         "expected a section of keys (got " + shown(entry.second) + ")",
                         "Indent its keys below it, e.g. '" + name + ":' then '  " +
                             std::string(leaf_name(first_key_in(path))) + ": ...'.");
                sections_[path] = where;
                if (entry.second.IsMap()) collect(entry.second, path);
            } else {
                fail_unknown(where, path, path, top_level_names(true));
            }
        }
    }

    void apply_override(const std::string& assignment) {
        const std::string where = "--set " + assignment;
        const auto eq = assignment.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(where + ": expected key=value, e.g. --set particles.spacing=0.002");
        const std::string path = assignment.substr(0, eq);
        const CaseKey* key = find_case_key(path);
        if (!key || is_item_key(*key)) {
            if (is_section(path))
                fail(where, path, "is a section, not a key",
                     "Set one of its keys, e.g. --set " + first_key_in(path) + "=...");
            fail_unknown(where, path, path, top_level_names(false));
        }
        try {
            // Erase first: assigning onto a held YAML::Node would rewrite the file's node.
            given_.erase(path);
            given_.emplace(path, Given{YAML::Load(assignment.substr(eq + 1)), where, false});
        } catch (const YAML::ParserException& e) {
            fail(where, path, "the value is not valid YAML (" + e.msg + ")",
                 "Write lists as [a, b] and quote text with spaces.");
        }
    }

    // Where to point for a key the file leaves out: its innermost section, else the file.
    std::string where_missing(std::string_view path) const {
        for (auto dot = path.rfind('.'); dot != std::string_view::npos; dot = path.rfind('.')) {
            path = path.substr(0, dot);
            if (const auto it = sections_.find(std::string(path)); it != sections_.end())
                return it->second;
        }
        return root_where_;
    }

    // Where the file gives `path`, or its element `index` when `path` holds a list.
    std::string where_given(std::string_view path, std::optional<std::size_t> index = {}) const {
        const auto it = given_.find(std::string(path));
        if (it == given_.end()) return where_missing(path);
        const Given& given = it->second;
        if (!index || !given.in_file || !given.node.IsSequence()) return given.where;
        return location(label_, given.node[*index].Mark());
    }

    void resolve(const CaseKey& key) {
        const std::string path(key.path);
        const auto it = given_.find(path);
        if (it != given_.end()) {
            const Given& given = it->second;
            assign({key, path, given.node, given.where, given.in_file ? label_ : ""}, 0);
        } else if (key.required) {
            fail_missing(key, path, where_missing(path));
        } else {
            assign_default(key, path, where_missing(path), 0);
        }
    }

    void assign_default(const CaseKey& key, const std::string& path, const std::string& where,
                        std::size_t item) {
        assign({key, path, YAML::Load(std::string(default_for(key, case_.dimension, case_.scheme))), where, ""},
               item);
    }

    void assign(const Value& v, std::size_t item) {
        const CaseField field = v.key.field(case_, item);
        const int dim = case_.dimension;
        switch (v.key.type) {
            case KeyType::text: *std::get<std::string*>(field) = to_text(v, v.node); break;
            case KeyType::path: *std::get<std::string*>(field) = to_path(v); break;
            case KeyType::choice: store_choice(v.key, field, to_choice(v, v.node, dim)); break;
            case KeyType::boolean: *std::get<bool*>(field) = to_bool(v); break;
            case KeyType::integer: *std::get<int*>(field) = to_bounded_integer(v); break;
            case KeyType::number: *std::get<double*>(field) = to_bounded_number(v, v.node); break;
            case KeyType::sign: *std::get<int*>(field) = to_sign(v); break;
            case KeyType::vector: *std::get<Vec3*>(field) = to_vector(v, dim); break;
            case KeyType::number_list: *std::get<Numbers*>(field) = to_numbers(v); break;
            case KeyType::choice_list: store_choices(field, to_choices(v), v.key); break;
            case KeyType::item_list: assign_items(v, field); break;
        }
    }

    static bool to_bool(const Value& v) {
        bool x = false;
        if (!v.node.IsScalar() || !YAML::convert<bool>::decode(v.node, x))
            v.fail("expected true or false", v.node);
        return x;
    }

    static int to_bounded_integer(const Value& v) {
        const int x = to_integer(v, v.node);
        check_range(v, v.node, x);
        return x;
    }

    static double to_bounded_number(const Value& v, const YAML::Node& n) {
        const double x = to_number(v, n);
        check_range(v, n, x);
        return x;
    }

    static int to_sign(const Value& v) {
        const int x = to_integer(v, v.node);
        if (x != 1 && x != -1) v.fail("must be 1 or -1", v.node);
        return x;
    }

    static std::vector<double> to_numbers(const Value& v) {
        std::vector<double> out;
        for (const auto& n : elements(v)) out.push_back(to_bounded_number(v, n));
        return out;
    }

    std::vector<std::size_t> to_choices(const Value& v) const {
        std::vector<std::size_t> out;
        for (const auto& n : elements(v)) out.push_back(to_choice(v, n, case_.dimension));
        return out;
    }

    // Relative to the case file's folder, made absolute so that the result reads back the same.
    std::string to_path(const Value& v) const {
        const std::string text = to_text(v, v.node);
        if (text.empty()) return text;
        const fs::path resolved = (base_dir_ / text).lexically_normal();
        // The error_code overload: a path the OS rejects (too long, no permission) is bad
        // input, not a std::filesystem_error escaping the reader.
        std::error_code ec;
        const fs::file_status status = fs::status(resolved, ec);
        if (fs::is_regular_file(status)) return resolved.string();
        if (ec && status.type() != fs::file_type::not_found)
            v.fail("cannot use the path " + resolved.string() + " (" + ec.message() + ")", v.node);
        v.fail("no such file: " + resolved.string(), v.node);
    }

    void assign_items(const Value& v, CaseField list) {
        const auto items = elements(v);
        resize_items(list, items.size());
        for (std::size_t i = 0; i < items.size(); ++i) {
            const std::string path = v.path + "[" + std::to_string(i) + "]";
            const std::string where = v.at(items[i]);
            if (!items[i].IsMap())
                fail(where, path, "expected a map of keys (got " + shown(items[i]) + ")",
                     "Write each item like '- " + item_example(v.key) + "'.");
            const auto entries = item_entries(v, items[i], path);
            for (const CaseKey* key : item_keys(v.key)) {
                const std::string name(leaf_name(key->path));
                const auto it = entries.find(name);
                const std::string key_path = path + "." + name;
                if (it != entries.end())
                    assign({*key, key_path, it->second.node, it->second.where, v.file}, i);
                else if (key->required)
                    fail_missing(*key, key_path, where);
                else
                    assign_default(*key, key_path, where, i);
            }
        }
    }

    // An item's values by key name, each checked to be a known key given once.
    std::map<std::string, Given> item_entries(const Value& list, const YAML::Node& item,
                                              const std::string& path) const {
        const auto names = item_names(list.key);
        std::map<std::string, Given> entries;
        for (const auto& entry : item) {
            const std::string where = list.at(entry.first);
            const std::string name = shown(entry.first);
            if (std::find(names.begin(), names.end(), name) == names.end())
                fail_unknown(where, path + "." + name, name, names);
            if (entries.contains(name))
                fail(where, path + "." + name, "given twice", "Keep one of the two entries.");
            const std::string at = list.file.empty() ? list.where : value_where(list.file, entry);
            entries.emplace(name, Given{entry.second, at});
        }
        return entries;
    }

    // Checks that tie keys together, once every key has its value.
    void check_relations() {
        check_times();
        check_wall_exponents();
        check_domain();
        if (case_.fluid_boxes.empty() && !case_.inlet.active())
            fail(where_given("geometry.fluid_boxes"), "geometry.fluid_boxes",
                 "needs at least one box when no inlet feeds the run (got [])",
                 "Add an item such as '- " +
                     item_example(*find_case_key("geometry.fluid_boxes")) + "', or an inlet.");
        check_boxes("geometry.fluid_boxes", case_.fluid_boxes);
        check_boxes("geometry.wall_boxes", case_.wall_boxes);
        check_boxes("geometry.wall_planes", case_.wall_planes);
        check_boxes("geometry.outlets", case_.outlets);
        check_inlet();
        check_geometry_file();
        check_thermal();
        if (case_.validation.type == "stagnation" && (case_.probes.empty() || !case_.inlet.active()))
            fail(where_given("validation.type"), "validation.type",
                 "'stagnation' compares the first of output.probes with the inlet jet's stagnation pressure, but the case has " +
                     std::string(case_.probes.empty() ? "no output.probes" : "no inlet"),
                 "Add a probe at the stagnation point (output.probes: [{at: [...]}]) and an inlet, or choose another validation.type.");
    }

    // Thermal keys mean something only with thermal.enabled; a held die has no properties of its own.
    void check_thermal() {
        ThermalSpec& t = case_.thermal;
        for (const auto& [path, given] : given_) {
            if (!key_ignored(case_, path)) continue;
            if (!t.enabled)
                fail(given.where, path, "is given, but thermal.enabled is false, so it would be ignored",
                     "Set 'thermal.enabled: true' to simulate heat transfer, or remove the thermal keys.");
            if (path.starts_with("thermal.melt."))
                fail(given.where, path, "is given together with thermal.melt.fraction_temperatures, whose first and last "
                     "temperatures are the solidus and the liquidus",
                     "Remove it, or remove the table to freeze linearly between solidus and liquidus.");
            fail(given.where, path,
                 "is given together with thermal.die.heat_transfer_coefficient, which holds the die at its "
                 "temperature (it does not conduct)",
                 "Remove the die's properties to keep the interface coefficient, or set "
                 "heat_transfer_coefficient to 0 for a conducting die.");
        }
        if (!t.enabled && case_.picture_field == "temperature")
            fail(where_given("output.picture_field"), "output.picture_field",
                 "'temperature' needs heat transfer, but thermal.enabled is false",
                 "Set 'thermal.enabled: true', or colour by pressure or speed.");
        if (!t.enabled) return;
        check_fraction_table();
        if (t.solidus > t.liquidus)
            fail(where_given("thermal.melt.solidus"), "thermal.melt.solidus",
                 "is above thermal.melt.liquidus (" + format_number(t.solidus) + " > " + format_number(t.liquidus) + ")",
                 "The solidus is the lower end of the freezing range: give solidus <= liquidus.");
    }

    // A liquid-fraction table: temperatures rising, fractions from 0 to 1 never falling; its
    // ends become the solidus and the liquidus.
    void check_fraction_table() {
        ThermalSpec& t = case_.thermal;
        const std::vector<double>&T = t.fraction_temperatures, &f = t.liquid_fractions;
        if (T.empty() && f.empty()) return;
        const char* temperatures = "thermal.melt.fraction_temperatures";
        const char* fractions = "thermal.melt.liquid_fractions";
        if (T.size() != f.size() || T.size() < 2)
            fail(where_given(T.empty() ? fractions : temperatures), T.empty() ? fractions : temperatures,
                 "needs as many entries as " + std::string(T.empty() ? temperatures : fractions) + ", at least two (got " +
                     std::to_string(T.size()) + " temperatures and " + std::to_string(f.size()) + " fractions)",
                 "Give the liquid fraction at each temperature, e.g. 'fraction_temperatures: [540, 577, 595]' with "
                 "'liquid_fractions: [0, 0.5, 1]'.");
        for (std::size_t i = 1; i < T.size(); ++i)
            if (!(T[i] > T[i - 1]))
                fail(where_given(temperatures, i), temperatures,
                     "must rise (got " + format_number(T[i]) + " after " + format_number(T[i - 1]) + ")",
                     "List the temperatures from the solidus up to the liquidus.");
        for (std::size_t i = 1; i < f.size(); ++i)
            if (f[i] < f[i - 1])
                fail(where_given(fractions, i), fractions,
                     "must not fall as the temperature rises (got " + format_number(f[i]) + " after " + format_number(f[i - 1]) + ")",
                     "Melt only gains liquid as it heats: give non-decreasing fractions.");
        if (f.front() != 0 || f.back() != 1)
            fail(where_given(fractions), fractions,
                 "must run from 0 (at the solidus) to 1 (at the liquidus) (got " + format_number(f.front()) + " ... " +
                     format_number(f.back()) + ")",
                 "Start the table at the solidus with 0 and end it at the liquidus with 1.");
        t.solidus = T.front();
        t.liquidus = T.back();
    }

    // The drawing's format must suit the dimension: DXF outlines in 2D, CAD solids in 3D.
    void check_geometry_file() const {
        const std::string& file = case_.geometry_file.file;
        if (file.empty()) return;
        std::string ext = fs::path(file).extension().string();
        for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        const bool dxf = ext == ".dxf";
        const bool cad = ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep" ||
                         ext == ".brp" || ext == ".stl";
        if (case_.dimension == 2 && !dxf)
            fail(where_given("geometry.file"), "geometry.file",
                 "a 2D case reads a DXF drawing (got '" + ext + "')", "Give a .dxf file, or set dimension: 3 for a CAD solid.");
        if (case_.dimension == 3 && !cad)
            fail(where_given("geometry.file"), "geometry.file",
                 "a 3D case reads STEP, IGES, BREP or STL (got '" + ext + "')",
                 "Give a .step/.stp/.iges/.igs/.brep/.brp/.stl file, or set dimension: 2 for a DXF outline.");
    }

    void check_inlet() const {
        const InletSpec& in = case_.inlet;
        if (!in.active()) return;
        const int d = case_.dimension;
        const bool two_d_shape = in.shape == "segment", three_d_shape = in.shape == "rectangle" || in.shape == "circle";
        if ((two_d_shape && d != 2) || (three_d_shape && d != 3))
            fail(where_given("inlet.shape"), "inlet.shape",
                 "'" + in.shape + "' is a " + (two_d_shape ? "2D" : "3D") + " inlet but dimension is " + std::to_string(d),
                 d == 2 ? "In 2D use 'segment' or 'geometry'." : "In 3D use 'rectangle' or 'circle'.");
        if (in.shape == "geometry" && case_.geometry_file.file.empty())
            fail(where_given("inlet.shape"), "inlet.shape", "'geometry' takes the gate from the geometry file, but geometry.file is not set",
                 "Set geometry.file to a DXF with an inlet layer, or give the gate as 'segment' with centre, normal and width.");
        if (in.shape != "geometry") {
            double n2 = 0;
            for (int a = 0; a < d; ++a) n2 += in.normal[a] * in.normal[a];
            if (!(n2 > 0)) fail_missing_value("inlet.normal", "must be a non-zero direction into the cavity", "e.g. 'normal: [1, 0]'");
        }
        if ((in.shape == "segment" || in.shape == "rectangle") && !(in.width > 0))
            fail_missing_value("inlet.width", "must be above 0 for a " + in.shape + " inlet", "Give the gate width in metres.");
        if (in.shape == "rectangle" && !(in.height > 0))
            fail_missing_value("inlet.height", "must be above 0 for a rectangle inlet", "Give the gate height in metres.");
        if (in.shape == "circle" && !(in.radius > 0))
            fail_missing_value("inlet.radius", "must be above 0 for a circle inlet", "Give the gate radius in metres.");
        check_shot_profile();
    }

    void check_shot_profile() const {
        const InletSpec& in = case_.inlet;
        const bool table = !in.profile_time.empty() || !in.profile_velocity.empty();
        if (table == (in.velocity > 0))
            fail_missing_value("inlet.velocity",
                               table ? "is given together with inlet.profile" : "must be above 0 when there is no inlet.profile",
                               "Give either a constant 'velocity' or a 'profile' with 'time' and 'velocity' lists.");
        if (!table) return;
        if (in.profile_time.size() != in.profile_velocity.size())
            fail(where_given("inlet.profile.velocity"), "inlet.profile.velocity",
                 "has " + std::to_string(in.profile_velocity.size()) + " entries but inlet.profile.time has " +
                     std::to_string(in.profile_time.size()),
                 "Give one velocity per time.");
        for (std::size_t i = 1; i < in.profile_time.size(); ++i)
            if (!(in.profile_time[i] > in.profile_time[i - 1]))
                fail(where_given("inlet.profile.time", i), "inlet.profile.time",
                     "must increase (entry " + std::to_string(i) + " is " + format_number(in.profile_time[i]) +
                         " after " + format_number(in.profile_time[i - 1]) + ")",
                     "List the times in increasing order.");
        bool moving = false;
        for (std::size_t i = 0; i < in.profile_velocity.size(); ++i) {
            if (in.profile_velocity[i] < 0)
                fail(where_given("inlet.profile.velocity", i), "inlet.profile.velocity",
                     "must not be negative (entry " + std::to_string(i) + " is " + format_number(in.profile_velocity[i]) + ")",
                     "The inlet only pushes melt in; give velocities >= 0.");
            moving = moving || in.profile_velocity[i] > 0;
        }
        if (!moving)
            fail(where_given("inlet.profile.velocity"), "inlet.profile.velocity", "is zero throughout",
                 "Give a shot profile that moves, e.g. 'velocity: [0.3, 8.7]'.");
    }

    [[noreturn]] void fail_missing_value(std::string_view path, const std::string& problem, const std::string& fix) const {
        fail(where_given(path), path, problem, fix);
    }

    void check_times() const {
        const Case& c = case_;
        if (!(c.end_time > c.start_time))
            fail(where_given("time.end"), "time.end",
                 "must be later than time.start (got " + format_number(c.end_time) +
                     " with time.start " + format_number(c.start_time) + ")",
                 "Set time.end above time.start.");
        for (std::size_t i = 0; i < c.output_times.size(); ++i) {
            const double t = c.output_times[i];
            if (t < c.start_time || t > c.end_time)
                fail(where_given("time.output_times", i), "time.output_times",
                     "each time must lie within [time.start, time.end] = [" +
                         format_number(c.start_time) + ", " + format_number(c.end_time) +
                         "] (got " + format_number(t) + ")",
                     "Remove it or widen the run's time span.");
        }
    }

    void check_wall_exponents() const {
        if (case_.lj_n1 > case_.lj_n2) return;
        const char* blamed = given_.contains("walls.lj_n1") ? "walls.lj_n1" : "walls.lj_n2";
        fail(where_given(blamed), blamed,
             "walls.lj_n1 must exceed walls.lj_n2 (got " + std::to_string(case_.lj_n1) + " and " +
                 std::to_string(case_.lj_n2) + ")",
             "The repulsive exponent is the larger one, e.g. 'lj_n1: 12' and 'lj_n2: 4'.");
    }

    void check_domain() const {
        const Case& c = case_;
        if (std::none_of(c.periodic.begin(), c.periodic.end(), [](bool p) { return p; })) return;
        for (const char* corner : {"domain.min", "domain.max"})
            if (!given_.contains(corner))
                fail_missing(*find_case_key(corner), corner, where_given("domain.periodic"));
        for (int a = 0; a < c.dimension; ++a)
            if (c.periodic[a] && !(c.domain_min[a] < c.domain_max[a]))
                fail(where_given("domain.max"), "domain.max",
                     "must be above domain.min on periodic axis " + std::string(1, "xyz"[a]) +
                         " (got min " + shown(c.domain_min, c.dimension) + ", max " +
                         shown(c.domain_max, c.dimension) + ")",
                     "A periodic axis wraps from domain.min to domain.max, so give min < max.");
    }

    template <class Box>
    void check_boxes(std::string_view list, const std::vector<Box>& boxes) const {
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const Box& box = boxes[i];
            for (int a = 0; a < case_.dimension; ++a) {
                if (a == skip_axis(box) || box.min[a] < box.max[a]) continue;
                fail(where_given(list, i), std::string(list) + "[" + std::to_string(i) + "].max",
                     "must be above min on axis " + std::string(1, "xyz"[a]) + " (got min " +
                         shown(box.min, case_.dimension) + ", max " +
                         shown(box.max, case_.dimension) + ")",
                     "Give the lower corner as min and the upper corner as max.");
            }
        }
    }

    std::string label_;
    fs::path base_dir_;
    std::string root_where_;
    std::map<std::string, Given> given_;
    std::map<std::string, std::string> sections_;  // where each section's key is
    Case case_;
};

// Writes nested sections for dotted paths; the table keeps each section's keys together.
class Writer {
public:
    std::string write(const Case& resolved) {
        Case c = resolved;  // the schema's field accessors take a mutable Case
        out_ << YAML::BeginMap;
        for (const auto& key : case_keys()) {
            if (is_item_key(key) || key_ignored(c, key.path)) continue;
            enter_sections(sections_of(key.path));
            out_ << YAML::Key << std::string(leaf_name(key.path)) << YAML::Value;
            emit(key, c, 0);
        }
        enter_sections({});
        out_ << YAML::EndMap;
        return std::string(out_.c_str()) + "\n";
    }

private:
    // Closes the open sections that `wanted` does not share and opens the ones it adds.
    void enter_sections(const std::vector<std::string>& wanted) {
        std::size_t common = 0;
        while (common < open_.size() && common < wanted.size() && open_[common] == wanted[common])
            ++common;
        for (; open_.size() > common; open_.pop_back()) out_ << YAML::EndMap;
        for (; open_.size() < wanted.size(); open_.push_back(wanted[open_.size()]))
            out_ << YAML::Key << std::string(leaf_name(wanted[open_.size()])) << YAML::Value
                 << YAML::BeginMap;
    }

    void emit(const CaseKey& key, Case& c, std::size_t item) {
        const CaseField field = key.field(c, item);
        switch (key.type) {
            case KeyType::text:
            case KeyType::path: out_ << *std::get<std::string*>(field); break;
            case KeyType::choice: out_ << choice_text(key, field); break;
            case KeyType::boolean: out_ << *std::get<bool*>(field); break;
            case KeyType::integer:
            case KeyType::sign: out_ << *std::get<int*>(field); break;
            case KeyType::number: out_ << format_number(*std::get<double*>(field)); break;
            case KeyType::vector: emit_vector(*std::get<Vec3*>(field), c.dimension); break;
            case KeyType::number_list: emit_numbers(*std::get<Numbers*>(field)); break;
            case KeyType::choice_list: emit_choices(key, field); break;
            case KeyType::item_list: emit_items(key, c, field); break;
        }
    }

    static std::string choice_text(const CaseKey& key, CaseField field) {
        if (auto* text = std::get_if<std::string*>(&field)) return **text;
        if (auto* index = std::get_if<int*>(&field)) return std::string(key.choices.at(**index));
        return std::string(key.choices.at(static_cast<std::size_t>(*std::get<WallSlip*>(field))));
    }

    void emit_vector(const Vec3& v, int dimension) {
        emit_numbers({v.begin(), v.begin() + std::clamp(dimension, 0, 3)});
    }

    void emit_numbers(const std::vector<double>& values) {
        out_ << YAML::Flow << YAML::BeginSeq;
        for (double x : values) out_ << format_number(x);
        out_ << YAML::EndSeq;
    }

    void emit_choices(const CaseKey& key, CaseField field) {
        out_ << YAML::Flow << YAML::BeginSeq;
        if (auto* names = std::get_if<std::vector<std::string>*>(&field)) {
            for (const auto& name : **names) out_ << name;
        } else {
            const auto& flags = *std::get<std::array<bool, 3>*>(field);
            for (std::size_t a = 0; a < flags.size(); ++a)
                if (flags[a]) out_ << std::string(key.choices[a]);
        }
        out_ << YAML::EndSeq;
    }

    void emit_items(const CaseKey& list, Case& c, CaseField field) {
        const std::size_t count = item_count(field);
        if (count == 0) out_ << YAML::Flow;
        out_ << YAML::BeginSeq;
        for (std::size_t i = 0; i < count; ++i) {
            out_ << YAML::BeginMap;
            for (const CaseKey* key : item_keys(list)) {
                out_ << YAML::Key << std::string(leaf_name(key->path)) << YAML::Value;
                emit(*key, c, i);
            }
            out_ << YAML::EndMap;
        }
        out_ << YAML::EndSeq;
    }

    YAML::Emitter out_;
    std::vector<std::string> open_;
};

std::string read_file(const std::string& path) {
    std::error_code ec;
    const std::string fix = ". Check the path; a relative path starts from " +
                            fs::current_path(ec).string() + ".";
    const std::string what = path + ": cannot read the case file: ";
    if (fs::is_directory(path, ec)) throw InputError(what + "it is a folder" + fix);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(what + std::strerror(errno) + fix);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

Case read_case(const std::string& path, const std::vector<std::string>& overrides) {
    return read_case_text(read_file(path), path, overrides);
}

Case read_case_text(const std::string& yaml_text, const std::string& file_label,
                    const std::vector<std::string>& overrides) {
    return Reader(file_label).read(yaml_text, overrides);
}

std::string case_to_yaml(const Case& c) { return Writer().write(c); }

}  // namespace sphcast
