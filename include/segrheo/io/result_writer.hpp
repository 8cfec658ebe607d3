// Text forms of a solver result: profile.csv (header comments give the unit of every column) and
// summary.yaml (key: value with the unit and meaning in a comment).
#pragma once

#include <string>

#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

std::string profile_csv(const Profile& profile, const Case& c);
// timeseries.csv of a transient run (units in header comments).
std::string time_series_csv(const TimeSeries& series, const Case& c);
// spacetime.csv: f_L(y, t) in blocks of constant t, for gnuplot's pm3d.
std::string space_time_csv(const SpaceTimeMap& map, const Case& c);
// File name of the snapshot at `time`, e.g. "profile_t00000100.000.csv" (sorts by time).
std::string snapshot_name(double time);
std::string summary_yaml(const SolverResult& result, const Case& c, double run_seconds);
// The summary as aligned "key = value unit" lines for the terminal.
std::string summary_text(const SolverResult& result, double run_seconds);

}  // namespace segrheo
