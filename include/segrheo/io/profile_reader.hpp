// Reads a profile CSV (profile.csv of an earlier run, or a user's file) for initial conditions:
// '#' comment lines, a header naming the columns, then numbers. Needs columns y and f_L; u is
// optional. A previous run's profile.csv resumes a long transient where it stopped; f_L within
// 1e-3 outside [0, 1] (a solver tolerance) is clipped into it.
#pragma once

#include <string>

#include "segrheo/dae/transient_solver.hpp"

namespace segrheo {

// Throws ConfigError naming the file and the line.
InitialProfile read_profile_csv(const std::string& path);

}  // namespace segrheo
