// Text forms of a solver result: profile.csv (header comments give the unit of every column) and
// summary.yaml (key: value with the unit and meaning in a comment).
#pragma once

#include <string>

#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

std::string profile_csv(const Profile& profile, const Case& c);
std::string summary_yaml(const SolverResult& result, const Case& c, double run_seconds);
// The summary as aligned "key = value unit" lines for the terminal.
std::string summary_text(const SolverResult& result, double run_seconds);

}  // namespace segrheo
