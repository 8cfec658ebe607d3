// Loading and validating DEM calibration case files (YAML; a top-level `dem:` section marks one).
// Every problem is collected and reported at once as a ConfigError naming the file, the dotted key
// and the line, as for continuum cases (yaml_reader.hpp). Schema: docs/case-format.md.
#pragma once

#include <string>

#include "segrheo/calibrate/dem_case.hpp"
#include "segrheo/io/case_overrides.hpp"

namespace segrheo {

// True when the YAML text has a top-level `dem` key (a DEM case rather than a continuum one);
// false for text that does not parse (the continuum loader then reports the syntax error).
bool is_dem_case_text(const std::string& text);

// With `overrides` (--set) applied to the file's values first (io/case_overrides.hpp). Throw
// ConfigError.
DemCase load_dem_case_text(const std::string& text, const std::string& source,
                           const CaseOverrides& overrides = {});
DemCase load_dem_case_file(const std::string& path, const CaseOverrides& overrides = {});

}  // namespace segrheo
