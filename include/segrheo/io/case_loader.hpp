// Loading and validating case files (YAML). Every problem is collected and reported at once as a
// ConfigError naming the file, the dotted key and the line; the loader never crashes on any bytes.
// The schema is documented in docs/case-format.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "segrheo/io/case_overrides.hpp"
#include "segrheo/model/case.hpp"

namespace segrheo {

struct LoadedCase {
  Case value;
  std::vector<std::string> warnings;  // things the case sets but the chosen models do not use
};

// Reads and validates the case file at `path`, with `overrides` (--set) applied to its values
// first (io/case_overrides.hpp). Throws ConfigError.
LoadedCase load_case_file(const std::string& path, const CaseOverrides& overrides = {});

// Validates YAML text; `source` names it in messages. Throws ConfigError.
LoadedCase load_case_text(const std::string& text, const std::string& source,
                          const CaseOverrides& overrides = {});

// The case with every default filled in, as YAML that load_case_text accepts again. Its
// output.directory is written absolute, or as `directory_as` (a path relative to where the
// resolved case will be, for a case that travels: an emitted sweep's).
std::string resolved_case_yaml(const Case& c,
                               const std::optional<std::string>& directory_as = std::nullopt);

// The nearest of `candidates` to `word` by edit distance, or "" when none is close.
std::string nearest_key(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace segrheo
