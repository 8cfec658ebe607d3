// run_calibration: `segrheo calibrate CASE.yaml`, a DemCase from a fresh scene (or from where an
// interrupted run stopped) to its results: the intruder protocol's calibration file, the
// rheology sweep's mu(I)/phi(I) file, or a mixture's profiles. Below, a "cycle" is one unit of
// work of any of them: an intruder cycle, an incline, a mixture window.
//
// Work directory: the output directory's staging sibling "<dir>.incomplete" (staged_output.hpp,
// kept on failure). It holds
//   case.yaml                  the case text the run started from (a resume must use the same)
//   checkpoint_<N>.bin         the simulation after N finished cycles (0: after the intruders'
//                              start-up; before anything for the sweep and the mixture);
//                              only the newest is kept
//   cycles/cycle_<k>.txt       the record of cycle k (cycle_record_io.hpp)
//   snapshots/*.lammpstrj      LAMMPS dump snapshots, when output.snapshot_interval > 0
// A run resumes from the largest N whose checkpoint and cycle files 0..N-1 all exist; with the
// same number of threads it then continues bit for bit as if it had not stopped.
// When every cycle is done the analysis writes its files (docs/case-format.md) and the whole
// directory moves to <dir>; an analysis that fails throws SolverError and keeps the directory.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "segrheo/calibrate/dem_case.hpp"
#include "segrheo/dem/protocol/calibration_analysis.hpp"
#include "segrheo/dem/protocol/rheology_fit.hpp"

namespace segrheo {

struct CalibrationProgress {
  std::string phase;  // "start-up", "hold", "track", "settle", "average"
  int cycle = 0, cycles = 0;
  double time = 0.0;          // simulated, sqrt(d_S/g)
  double wall_seconds = 0.0;  // since this process started the run
  // Rates over the last 30-60 s of wall time (since the start in the first 30 s), so that a
  // process that was stopped for a while (SIGSTOP, a suspended batch job) shows its current
  // speed; the ETA uses the same rate.
  double steps_per_second = 0.0;
  double particle_steps_per_second = 0.0;
  double eta_seconds = 0.0;  // estimate from the planned simulated time (holds may run longer)
};

struct CalibrationRunOptions {
  std::optional<std::string> output_directory;  // overrides output.directory
  bool resume = false;   // continue the interrupted run found in <dir>.incomplete
  bool restart = false;  // discard it and start again
  std::function<void(const CalibrationProgress&)> progress;
  // Pause once this many cycles are done in this process (a batch job with a time limit does a
  // share of the cycles per job, each continuing with resume); 0: no limit.
  int stop_after_cycles = 0;
};

struct CalibrationReport {
  bool complete = false;                     // false: paused (stop_after_cycles), no analysis yet
  int finished_cycles = 0;                   // cycles done, this process and before
  dem::Calibration calibration;              // intruder cases
  std::optional<dem::RheologyFit> rheology;  // rheology cases
  std::vector<dem::RheologyPoint> rheology_points;  // the bins it was fitted to
  std::vector<dem::CycleRecord> windows;            // mixture cases: one profile per window
  std::string output_directory;
  int resumed_cycles = 0;  // cycles found done in the work directory
  std::size_t grains = 0;  // mobile grains
  // Of the whole run, its earlier processes included (a resumed run; a run paused by an older
  // segrheo counts from its resume): what summary.yaml and calibration.yaml say.
  double wall_seconds = 0.0;
};

// Throws ConfigError for a case the protocol rejects, std::runtime_error for an interrupted run
// found without --resume/--restart, a resume of a different case, or I/O failures, and
// dem::BlowUpError when the simulation blows up.
CalibrationReport run_calibration(const DemCase& c, const std::string& case_text,
                                  const CalibrationRunOptions& options);

// calibration.yaml: what the run measured, what it `provides` to continuum cases
// (segregation.neutral_mass and drag_coefficient, diffusion.b), and the conditions. `run_by`: the
// command its header names (empty: `segrheo calibrate <case>`).
std::string calibration_yaml(const DemCase& c, const dem::Calibration& cal, double wall_seconds,
                             std::size_t grains, const std::string& run_by = {});

}  // namespace segrheo
