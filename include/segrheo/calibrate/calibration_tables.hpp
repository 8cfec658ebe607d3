// The CSV tables of a calibration (written by `segrheo calibrate` and `segrheo dem
// analyse-lammps` alike, so that the two codes' results compare column for column). Numbers with
// 10 significant digits; each file starts with a comment line stating every column's unit.
//   points.csv        one row per release mass: mass, trajectories, v_L and its standard error,
//                     the mean height, eta there, x = eta d_L v_L and its standard error
//   trajectories.csv  y(t) of every released intruder: cycle, intruder, mass, t, y
//   profile.csv       the depth profile averaged over the tracks: y, phi, u, gammadot, P, tau, mu,
//                     eta, I
#pragma once

#include <span>
#include <string>

#include "segrheo/dem/calibration_analysis.hpp"

namespace segrheo {

std::string points_csv(const dem::Calibration& cal);
std::string trajectories_csv(std::span<const dem::CycleRecord> cycles);
std::string profile_csv(const dem::FlowProfile& profile);

}  // namespace segrheo
