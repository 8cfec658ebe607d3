// The CSV tables of a calibration (written by `segrheo calibrate` and `segrheo dem
// analyse-lammps` alike, so that the two codes' results compare column for column). Numbers with
// 10 significant digits; each file starts with a comment line stating every column's unit.
//   points.csv        one row per release mass: mass, trajectories, v_L and its standard error,
//                     the mean height, eta there, x = eta d_L v_L and its standard error
//   trajectories.csv  y(t) of every released intruder: cycle, intruder, mass, t, y
//   profile.csv       the depth profile averaged over the tracks: y, phi, u, gammadot, P, tau, mu,
//                     eta, I
// and of a mixture run:
//   mixture_profiles.csv  every window's profile: window, t_start, y, phi, f_L, u (and f_<name>
//                         per species of a mixture of three or more)
//   profile.csv           the last window's, with the column names of `segrheo run`
//   summary.yaml          the conditions and each window's species' centres of mass
#pragma once

#include <span>
#include <string>
#include <vector>

#include "segrheo/calibrate/dem_case.hpp"
#include "segrheo/dem/protocol/calibration_analysis.hpp"

namespace segrheo {

std::string points_csv(const dem::Calibration& cal);
std::string trajectories_csv(std::span<const dem::CycleRecord> cycles);
std::string profile_csv(const dem::FlowProfile& profile);

// `names`: the species' names, smallest first, for the f_<name> columns of windows that carry
// every species' share (CycleProfile::species_fractions).
std::string mixture_profiles_csv(std::span<const dem::CycleRecord> windows,
                                 const std::vector<std::string>& names = {});
std::string mixture_last_profile_csv(const dem::CycleRecord& window,
                                     const std::vector<std::string>& names = {});
// `produced_by`: the command, for the header comment.
std::string mixture_summary_yaml(const DemCase& c, std::span<const dem::CycleRecord> windows,
                                 double wall_seconds, std::size_t grains,
                                 const std::string& produced_by);

}  // namespace segrheo
