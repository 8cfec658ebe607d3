// Reads reference data for `segrheo compare` and `segrheo fit` from a CSV file: '#' comment lines,
// a header naming the columns, then numbers. Needs columns y (d_S above the base) and f_L; u, phi,
// f_L_se, u_se and phi_se are read when present, and with three or more columns f_<name> beside
// f_L (a mixture of that many species by name, f_L the largest's) each species' share and its
// f_<name>_se; other columns are ignored (LAMMPS chunk averages or experiments reduced to a
// table). y must increase down the file.
#pragma once

#include <string>
#include <vector>

#include "segrheo/model/reference_profile.hpp"

namespace segrheo {

struct ReferenceCsvOptions {
  // Shares lie in [0, 1]; up to this much outside (a solver's round-off) is clipped into it.
  double share_slack = 1e-9;
  // The species whose f_<name> columns to read (a run of a known case); empty: those of the
  // header, three or more columns f_<word> that are not derived from another (f_L_se,
  // f_<name>_se, _low, _high, _ref, _pred, _diff).
  std::vector<std::string> species;
};

// Throws ConfigError naming the file, the column and the line.
ReferenceProfile read_reference_csv(const std::string& path,
                                    const ReferenceCsvOptions& options = {});

}  // namespace segrheo
