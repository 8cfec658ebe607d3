// Reads reference data for `segrheo compare` and `segrheo fit` from a CSV file: '#' comment lines,
// a header naming the columns, then numbers. Needs columns y (d_S above the base) and f_L; u, phi,
// f_L_se, u_se and phi_se are read when present, and with three or more columns f_<name> beside
// f_L (a mixture of that many species by name, f_L the largest's) each species' share and its
// f_<name>_se; other columns are ignored (LAMMPS chunk averages or experiments reduced to a
// table). y must increase down the file.
#pragma once

#include <string>

#include "segrheo/model/reference_profile.hpp"

namespace segrheo {

// Throws ConfigError naming the file, the column and the line. Shares lie in [0, 1]; up to
// share_slack outside it (a solver's tolerance, reading a run's own profile.csv) is clipped.
ReferenceProfile read_reference_csv(const std::string& path, double share_slack = 0.0);

}  // namespace segrheo
