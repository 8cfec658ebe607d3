// `segrheo sweep`: one case run at every point of a sweep plan (model/sweep_plan.hpp), on N
// threads at once, each point into its own directory with its resolved case, and one table of
// every point's summary (sweep.csv). The sweep's directory is written whole: points run into
// `<dir>.incomplete/points/`, and the directory appears when every point has been tried. A
// killed sweep run again with the same plan and case resumes: points with a finished result are
// kept, the others run. A point whose values the case refuses ("invalid") or whose solve fails
// ("failed") is recorded with its error and does not stop the others.
//
// For a cluster, emit_sweep writes the points as case files and a Slurm job-array script, and
// collect_sweep gathers their results into the same sweep.csv.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "segrheo/model/profile.hpp"
#include "segrheo/model/sweep_plan.hpp"
#include "segrheo/study/compare_case.hpp"

namespace segrheo {

struct SweepProgress {
  std::size_t done = 0, total = 0;  // points tried so far (resumed ones included), of all
  std::string point, status;        // the point just finished
  double wall_seconds = 0.0;
};

struct SweepOptions {
  std::string directory;   // the sweep's output directory
  CaseOverrides settings;  // --set values under every point
  int jobs = 1;            // points run at once (threads)
  bool restart = false;    // discard an interrupted sweep of another plan instead of refusing
  bool plot = true;        // sweep.gp and its PNGs (gnuplot), when the first axis is numeric
  std::vector<std::string> plot_quantities;    // summary keys to plot (default: kSweepPlotDefaults)
  const LoadedReference* reference = nullptr;  // rms of each point against it (f_L_rms, u_rms)
  ComparisonOptions range;                     // bins of the reference that count
  std::function<void(const SweepProgress&)> progress;
};

inline const std::vector<std::string> kSweepPlotDefaults = {"f_0L", "large_centre_of_mass",
                                                            "surface_velocity", "f_L_rms"};

struct SweepPointResult {
  SweepPoint point;
  std::string status;    // ok | invalid | failed | missing (collected: no result yet)
  bool resumed = false;  // its result was there from an earlier, interrupted run
  std::string error;
  std::vector<SummaryItem> summary;  // the run's summary.yaml, run_time included
  std::vector<std::string> warnings;
};

struct SweepReport {
  std::string directory;
  std::vector<std::string> axis_keys;
  bool zip = false;
  std::vector<SweepPointResult> points;
  std::size_t ok = 0, invalid = 0, failed = 0, resumed = 0;
  double wall_seconds = 0.0;
  std::vector<std::string> notices;  // e.g. no gnuplot
};

// Runs the sweep of the case file `case_path`. Throws ConfigError when the case (with
// options.settings) is refused, or every point is; std::invalid_argument for a bad plan;
// std::runtime_error when the directory holds an interrupted sweep of another plan or case (and
// not options.restart), or cannot be written.
SweepReport run_sweep(const std::string& case_path, const SweepPlan& plan,
                      const SweepOptions& options);

// "pNNNN: <error>" for each point of `plan` the case file refuses (what `segrheo check` says of
// a case's sweep: section). Throws ConfigError when the case itself is refused.
std::vector<std::string> refused_sweep_points(const std::string& case_path, const SweepPlan& plan,
                                              const CaseOverrides& settings);

// Writes the points as case files `cases/pNNNN.yaml` (each resolved, its output
// `../points/pNNNN`), `job_array.sh` (one Slurm array task per point, running
// `segrheo run`), and the plan, into `directory`, whole. Returns the number of points.
std::size_t emit_sweep(const std::string& case_path, const SweepPlan& plan,
                       const CaseOverrides& settings, const std::string& directory);

// Reads the points' results of an emitted sweep (`points/pNNNN/summary.yaml`; a point without
// one is "missing") and writes sweep.csv and the plots into `directory`.
SweepReport collect_sweep(const std::string& directory, const SweepOptions& options);

}  // namespace segrheo
