// The one rule for paths: a path written in a case file (output.directory, initial.file,
// calibration:) is relative to the folder of that case file, so that a case and its data travel
// together; a path given on the command line (--out, a reference) is relative to the working
// directory. docs/case-format.md states the rule for users.
#pragma once

#include <string>

namespace segrheo {

// `path` of a case file read from `case_source`, as a path usable from the working directory
// (lexically normalised; absolute paths are kept as they are).
std::string case_relative_path(const std::string& case_source, const std::string& path);

// The rule in a few words, for error messages about such paths.
inline constexpr const char* kCasePathRule = "paths in a case file are relative to its folder";

}  // namespace segrheo
