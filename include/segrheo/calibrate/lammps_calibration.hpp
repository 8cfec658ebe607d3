// LAMMPS runs into the calibration: the directory that `segrheo dem
// export-lammps` wrote and lmp ran in, read back as the dem::CycleRecords the engine's intruder
// protocol produces (intruder_protocol.hpp), so that dem::analyse_calibration gives m_N, c, phi and
// I from a LAMMPS run, and `segrheo dem analyse-lammps` writes the same files as `segrheo
// calibrate`.
//
// Per cycle c the run directory holds (lammps_export.hpp)
//   intruders.<c>.dump  id type y of the intruders every sample_interval from the release
//   grains.<c>.dump     id type radius mass x y z vx vy vz c_grain_stress[1..6] of every grain
//                       every profile_interval from the release; the stress is LAMMPS's compute
//                       stress/atom NULL virial, W_i,ab = -(1/2) sum_j r_ij,a F_ij,b (r_ij = x_i -
//                       x_j, F_ij the force on i from j), stress x volume, negative in compression
//   log.lammps          (optional) its "Total wall time"
// and the record of cycle c is, with y measured from base_top and t from the release:
//   trajectories  y(t) of intruder k (LAMMPS ids ascending = the protocol's order, as
//                 make_chute_scene appends them), t = f sample_interval, mass masses[(k + c) % n]
//                 (what the script set), diameter d_L;
//   profile       bins of profile_bin_width from base_top up to the highest grain top at release
//                 (the engine's count), averaged over the frames like DepthProfiles
//                 (depth_profiles.hpp):
//                   phi_b = sum_f sum_i V_i^b / (S V_b), V_i^b the exact sphere-slab volume (DP1)
//                   u_b   = sum_f sum_i V_i^b v_x,i / sum_f sum_i V_i^b (DP2) sigma_ab,b = (K_ab,b
//                   - sum_f sum_{i: centre in b} W_i,ab) / (S V_b)        (L1)
//                 with K the kinetic part of (DP4) about the bin's time-averaged mean flow, by
//                 centre, as the engine takes it. The minus sign makes (L1) compressive positive
//                 like the engine's: W_i,yy = -(1/2) sum_j r_ij,y F_ij,y < 0 for grains pressed
//                 together (F_ij along r_ij). The contact part is assigned to the grains' centres,
//                 half of each contact to each grain, where the engine spreads it along the
//                 branch (Irving-Kirkwood): the same mean in a bin of a uniform stress, a
//                 smoothing over a grain diameter where the stress varies;
//   msd           D of the small grains within msd_band of the tether at release (every k-th, at
//                 most msd_grains, as the engine picks them), from the grain frames of the first
//                 msd_time: lags in steps of profile_interval (the engine's msd_interval is finer),
//                 fit from msd_fit_from; 0 (msd_tracked 0) when that leaves fewer than two lags;
//   start_time    the release's timestep x dt; hold_duration the script's fixed hold (LAMMPS does
//                 not test the kinetic energy); kinetic_energy 0 (not dumped).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "segrheo/calibrate/dem_case.hpp"
#include "segrheo/dem/io/lammps_dump.hpp"
#include "segrheo/dem/protocol/calibration_analysis.hpp"

namespace segrheo {

// What a cycle's dumps do not say.
struct LammpsCycleContext {
  double dt = 0.0;                 // time step, sqrt(d_S/g)
  double base_top = 0.0;           // y of the top of the base, d_S
  double intruder_diameter = 0.0;  // d_L, d_S
  dem::IntruderProtocolSettings protocol;
};

// The context of a DEM case's export (its time step, base and intruders).
LammpsCycleContext lammps_cycle_context(const DemCase& c);

// The record of cycle `cycle` from its dumps; `grains` may be empty (no profile, no msd).
// std::runtime_error (naming `source`) when the frames are not the script's: a number of frames
// other than the track's, timesteps off the sample grid, missing columns or atoms.
dem::CycleRecord lammps_cycle_record(int cycle, std::span<const dem::LammpsDumpFrame> intruders,
                                     std::span<const dem::LammpsDumpFrame> grains,
                                     const LammpsCycleContext& context, const std::string& source);

// The record of mixture window `window` from its grain dump (lammps_export.hpp): the profile with
// f_L, the share of the large grains' (LAMMPS type kLargeType + 1) volume in each bin (DP1), or
// with mixture.species >= 3 every species' share (types species_type(k) + 1), f_L the largest's;
// start_time the first frame's; kinetic_energy 0 (not dumped). std::runtime_error as above.
dem::CycleRecord lammps_window_record(int window, std::span<const dem::LammpsDumpFrame> grains,
                                      const LammpsCycleContext& context,
                                      const dem::MixtureRunSettings& mixture,
                                      const std::string& source);

// Cycles (or mixture windows) 0 .. c.cycles - 1 of the run in `run_directory`; std::runtime_error
// when a dump is missing or short (an unfinished run) or malformed.
std::vector<dem::CycleRecord> read_lammps_cycles(const DemCase& c,
                                                 const std::string& run_directory);

// "Total wall time: H:MM:SS" of a LAMMPS log in seconds (the last one), or 0 without one.
double lammps_wall_seconds(const std::string& log_path);

struct LammpsAnalysisReport {
  dem::Calibration calibration;
  std::string output_directory;
  double lammps_wall_seconds = 0.0;       // from RUN_DIR/log.lammps, 0 when absent
  std::size_t grains = 0;                 // mobile grains (not of the base's type)
  std::vector<dem::CycleRecord> windows;  // a mixture run's windows (calibration then unused)
  int analysed = 0;                       // a mixture: windows read from their dumps this time
  bool complete = true;  // a mixture: every window analysed (else in OUT.incomplete)
};

// `segrheo dem analyse-lammps`. A mixture run: its windows, written as `segrheo calibrate` writes
// them (cycles/, case.yaml, mixture_profiles.csv, profile.csv, summary.yaml), so that `segrheo
// compare` takes the directory as a reference. An intruder run:
// read_lammps_cycles, dem::analyse_calibration, and calibration.yaml,
// points.csv, trajectories.csv, profile.csv and the records cycles/cycle_NNNN.txt
// (cycle_record_io.hpp) in `output_directory`, as `segrheo calibrate` writes them (staged:
// complete or unchanged).
LammpsAnalysisReport analyse_lammps_run(const DemCase& c, const std::string& run_directory,
                                        const std::string& output_directory);

}  // namespace segrheo
