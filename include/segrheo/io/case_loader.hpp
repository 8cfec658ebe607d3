// Loading and validating case files (YAML). Every problem is collected and reported at once as a
// ConfigError naming the file, the dotted key and the line; the loader never crashes on any bytes.
// The schema is documented in docs/case-format.md.
#pragma once

#include <string>
#include <vector>

#include "segrheo/model/case.hpp"

namespace segrheo {

struct LoadedCase {
  Case value;
  std::vector<std::string> warnings;  // things the case sets but the chosen models do not use
};

// Reads and validates the case file at `path`. Throws ConfigError.
LoadedCase load_case_file(const std::string& path);

// Validates YAML text; `source` names it in messages. Throws ConfigError.
LoadedCase load_case_text(const std::string& text, const std::string& source);

// The case with every default filled in, as YAML that load_case_text accepts again.
std::string resolved_case_yaml(const Case& c);

// The nearest of `candidates` to `word` by edit distance, or "" when none is close.
std::string nearest_key(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace segrheo
