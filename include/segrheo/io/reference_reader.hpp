// Reads reference data for `segrheo compare` and `segrheo fit` from a CSV file: '#' comment lines,
// a header naming the columns, then numbers. Needs columns y (d_S above the base) and f_L; u, phi,
// f_L_se, u_se and phi_se are read when present, other columns are ignored (LAMMPS chunk
// averages or experiments reduced to a table). y must increase down the file.
#pragma once

#include <string>

#include "segrheo/model/reference_profile.hpp"

namespace segrheo {

// Throws ConfigError naming the file, the column and the line.
ReferenceProfile read_reference_csv(const std::string& path);

}  // namespace segrheo
