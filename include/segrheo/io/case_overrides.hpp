// Overrides (model/case_override.hpp) applied to a case file's YAML tree before it is read, so
// that an overridden value is read and validated exactly as one in the file (a misspelt key gets
// the same "did you mean"); a problem with it is reported at the override, "<file> (--set
// KEY=VALUE)", instead of at a line of the file. The continuum loader and the DEM loader both
// take them.
#pragma once

#include <string>
#include <vector>

#include "segrheo/errors.hpp"
#include "segrheo/model/case_override.hpp"

namespace YAML {
class Node;  // yaml-cpp; only the loaders include it
}

namespace segrheo {

// Where a problem of an overridden value is reported: "<file> (--set KEY=VALUE)".
std::string override_source(const std::string& file, const CaseOverride& o);

// Writes each override into `root` (a map), creating the maps along its key. ConfigError, at
// the override, for a key whose path runs through a value or a list, or a VALUE that is not YAML.
void apply_case_overrides(YAML::Node& root, const CaseOverrides& overrides,
                          const std::string& source);

// The issues about an overridden key (the key itself, an item of it, or a section its path
// created) moved to the override; the others as they are.
std::vector<ConfigIssue> attribute_to_overrides(std::vector<ConfigIssue> issues,
                                                const CaseOverrides& overrides);

// The same for the loader's warnings ("<file>:<line>: 'KEY' ..." strings).
std::vector<std::string> attribute_warnings_to_overrides(std::vector<std::string> warnings,
                                                         const std::string& file,
                                                         const CaseOverrides& overrides);

// The case text with the overrides applied, as YAML (a record of what was run: the DEM run's
// case.yaml); `text` itself when there are none. Comments of the file are not kept.
std::string case_text_with_overrides(const std::string& text, const CaseOverrides& overrides,
                                     const std::string& source);

}  // namespace segrheo
