#pragma once
// The case-file schema: one row per key with its type, default, allowed values, unit and
// meaning. The reader, case_to_yaml and docs/case-format.md all come from this table, so
// every default lives here and only here.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sphcast/case/case.hpp"

namespace sphcast {

enum class KeyType {
    text,         // any string
    path,         // a file, relative to the case file's folder
    choice,       // one of `choices`
    boolean,
    integer,
    number,       // finite
    sign,         // +1 or -1
    vector,       // `dimension` numbers
    number_list,  // any count of numbers
    choice_list,  // any count of `choices`
    item_list,    // a list of maps whose keys are the rows "<path>[].<key>"
};

// One end of an allowed interval.
struct Bound {
    double value;
    bool inclusive;
};

// Where a key's value lives in a Case. A choice stored as int or WallSlip holds the index
// of the choice; a choice_list stored as array<bool, 3> flags the chosen indices.
using CaseField = std::variant<std::string*, bool*, int*, double*, std::array<double, 3>*,
                               std::vector<double>*, std::vector<std::string>*,
                               std::array<bool, 3>*, WallSlip*, std::vector<FluidBoxSpec>*,
                               std::vector<WallBoxSpec>*, std::vector<WallPlaneSpec>*,
                               std::vector<BoxSpec>*, std::vector<ProbeSpec>*>;

struct CaseKey {
    std::string_view path{};  // dotted; rows inside list items read "<list>[].<key>"
    KeyType type{};
    bool required = false;
    std::string_view default_yaml{};  // YAML text; empty where required
    std::string_view default_3d{};    // the 3D default where it differs from default_yaml
    std::string_view modern_default{};  // the default under numerics.scheme: modern, where it differs
    std::string_view modern_default_3d{};  // the same in 3D, where it differs from modern_default
    std::optional<Bound> min{};
    std::optional<Bound> max{};
    std::vector<std::string_view> choices{};
    bool per_axis = false;     // choices come in x, y, z thirds: the z third is not valid in 2D
    std::string_view example{};  // a valid value for messages where there is no default
    std::string_view unit{};
    std::string_view doc{};
    CaseField (*field)(Case&, std::size_t item) = nullptr;  // `item` indexes list rows
};

// The table, in file order: the keys of a section are contiguous (case_to_yaml relies on
// it), and `dimension` precedes every vector (the reader resolves keys in this order).
const std::vector<CaseKey>& case_keys();
const CaseKey* find_case_key(std::string_view path);

bool is_item_key(const CaseKey& key);
std::vector<const CaseKey*> item_keys(const CaseKey& list);   // the rows of a list's items
std::string_view leaf_name(std::string_view path);            // "fluid.density" -> "density"
std::vector<std::string_view> allowed_choices(const CaseKey& key, int dimension);
// The default of a key for the dimension and the scheme preset (numerics.scheme).
std::string_view default_for(const CaseKey& key, int dimension, std::string_view scheme = "paper");
std::string_view example_for(const CaseKey& key);  // example, else the 2D default
std::string describe_range(const CaseKey& key);    // "> 0", "[1, 3]"; empty when unbounded
bool in_range(const CaseKey& key, double value);    // false for NaN

// Keys whose value another key makes meaningless: the thermal keys while thermal.enabled is
// false, solidus and liquidus beside a liquid-fraction table (its ends are they), the die's
// properties while the die is held behind a heat_transfer_coefficient. The
// reader refuses them when given; case_to_yaml leaves them out.
bool key_ignored(const Case& c, std::string_view path);

// The shortest text that reads back as the same double.
std::string format_number(double value);

// The table as markdown, pasted into docs/case-format.md (a test keeps them equal).
std::string schema_markdown();

}  // namespace sphcast
