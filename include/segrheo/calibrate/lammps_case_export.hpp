// export_lammps_case: `segrheo dem export-lammps CASE.yaml`, the scene of a DEM calibration case
// (the same grains, seed for seed, as `segrheo calibrate` starts from) with its contact law and
// intruder protocol as a LAMMPS input (lammps_export.hpp), so that paper-scale statistics can be
// run with MPI elsewhere and read back (lammps_dump.hpp).
#pragma once

#include <string>

#include "segrheo/calibrate/dem_case.hpp"

namespace segrheo {

struct LammpsCaseExport {
  std::string input;       // path of the input script
  std::size_t grains = 0;  // all grains, base included
};

// Writes DIRECTORY/in.segrheo, scene.data and (with intruders) intruder_repulsion.table through a
// staging directory, so DIRECTORY is complete or unchanged. Throws std::runtime_error on I/O
// failure, std::invalid_argument for a scene LAMMPS cannot reproduce.
LammpsCaseExport export_lammps_case(const DemCase& c, const std::string& directory);

}  // namespace segrheo
