// CaseRunner: runs a loaded case with the solver it names and writes the output directory
// (profile.csv, case.resolved.yaml, summary.yaml, plots) all at once, or nothing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "segrheo/dae/transient_solver.hpp"
#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

struct RunOptions {
  std::optional<std::string> output_directory;  // overrides output.directory
  std::optional<bool> plot;                     // overrides output.plot
  ProgressFn progress;                          // transient runs: (t, t_end, steps)
};

struct RunReport {
  SolverResult result;
  std::string output_directory;
  double run_seconds = 0.0;          // the solve alone
  std::vector<std::string> notices;  // e.g. "gnuplot not found: no plots"
};

// What `run` checks before solving beyond the case file itself: the initial profile a transient
// reads from a file (ConfigError naming the file and the line). `segrheo check` calls it too, so
// that check accepts exactly what run accepts.
void check_inputs(const Case& c);

// What a run will take, before it starts: memory and wall time of the solve, from measured
// costs (docs/theory.md, "Transient problem"): a transient needs about 0.95 kB per cell and
// 5e-7 s per cell and IDA step, and reaches steady state in about 500 steps at the default
// tolerances. A closed form takes milliseconds.
struct RunEstimate {
  double memory_bytes = 0.0;
  double seconds = 0.0;
  [[nodiscard]] bool worth_saying() const { return seconds > 10.0 || memory_bytes > 1e8; }
  // Beyond kRunMemoryLimit or kRunTimeLimit: `segrheo run` refuses it without --force.
  [[nodiscard]] bool over_limit() const {
    return memory_bytes > kRunMemoryLimit || seconds > kRunTimeLimit;
  }
  static constexpr double kRunMemoryLimit = 5e8;  // bytes
  static constexpr double kRunTimeLimit = 300.0;  // s
  [[nodiscard]] std::string text() const;         // "about 0.95 GB of memory and 4 min"
};
RunEstimate estimate_run(const Case& c);

// Solves without writing anything (the library entry point for scripts and tests). A result with
// a non-finite value where the columns define none is a SolverError, also for a Case built in
// code that the loader never saw.
SolverResult solve_case(const Case& c, const ProgressFn& progress = nullptr);

// Solves and writes. Throws SolverError or std::runtime_error; on a throw the output directory is
// left as it was before the run.
RunReport run_case(const Case& c, const RunOptions& options);

}  // namespace segrheo
