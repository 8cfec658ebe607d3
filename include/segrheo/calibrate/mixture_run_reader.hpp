// Reads the windows of a DEM mixture run (`segrheo calibrate` on a mixture case) back from its
// directory: the case it ran (case.yaml) and every window's record (cycles/cycle_NNNN.txt, the
// exact numbers). DIR may be a finished run or one still in progress (DIR.incomplete, or DIR when
// only DIR.incomplete exists), so a long run can be looked at while it goes on.
#pragma once

#include <string>
#include <vector>

#include "segrheo/calibrate/dem_case.hpp"

namespace segrheo {

struct MixtureRunRecords {
  DemCase dem_case;
  std::vector<dem::CycleRecord> windows;  // in order, window 0 first
  std::string directory;                  // the directory read
  bool complete = false;                  // as many windows as the case asks for
};

// True when `path` is a directory holding a DEM run (case.yaml and cycles/), or has an
// `.incomplete` sibling that does.
bool is_dem_run_directory(const std::string& path);

// Throws ConfigError when the directory holds no mixture run (another kind of DEM case, no
// records), std::runtime_error on a record that does not parse.
MixtureRunRecords read_mixture_run(const std::string& path);

}  // namespace segrheo
