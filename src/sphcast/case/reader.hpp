#pragma once
// Reads a YAML case file into a Case, filling defaults from the schema (case/schema.hpp).
// Every problem throws InputError with "FILE:LINE:COL: key 'a.b': what (got x). How to fix".
#include <string>
#include <vector>

#include "sphcast/case/case.hpp"

namespace sphcast {

// `overrides` are "--set" strings "key=value" (value parsed as YAML) that replace the
// file's value before validation.
Case read_case(const std::string& path, const std::vector<std::string>& overrides = {});

// As read_case, from text; `file_label` names the file in messages and is where relative
// paths in the case are resolved from (itself relative to the current directory).
Case read_case_text(const std::string& yaml_text, const std::string& file_label,
                    const std::vector<std::string>& overrides = {});

// The fully resolved case, every key written; read_case_text reads it back to an equal Case.
std::string case_to_yaml(const Case& c);

}  // namespace sphcast
