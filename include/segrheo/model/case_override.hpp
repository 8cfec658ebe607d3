// A case value set from outside the file (`--set KEY=VALUE`, a sweep's point): a dotted key as in
// the case file and a YAML value. The loaders write overrides into the file's YAML tree before
// reading it (io/case_overrides.hpp), so an overridden value meets the same rules as the file's.
#pragma once

#include <string>
#include <vector>

namespace segrheo {

struct CaseOverride {
  std::string key;    // dotted, e.g. "segregation.k"
  std::string value;  // YAML text: a number, a word, or a flow list such as "[0, 100]"
  [[nodiscard]] std::string text() const { return key + "=" + value; }
};
using CaseOverrides = std::vector<CaseOverride>;

// "KEY=VALUE" as an override; std::invalid_argument (with what is wrong) when there is no '=',
// KEY is not dotted words (letters, digits, '_'; a word may name an item of a list, pairs[N]), or
// VALUE is empty or not one line.
CaseOverride parse_case_override(const std::string& argument);

}  // namespace segrheo
