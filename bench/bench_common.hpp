// Shared helpers of the benchmark programs: the Fig. 2(a) case with transient solver settings
// (built as YAML and validated by the case loader), wall-clock timing, and the provenance header
// (machine, date, command) every results file starts with.
#pragma once

#include <sched.h>

#include <optional>
#include <string>
#include <vector>

#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace bench {

// Transient solver settings of one benchmark configuration (the solver: section of a case file);
// every default is the library's (segrheo::SolverSettings), except the clustered grid's stretching.
struct TransientSettings {
  std::string scheme = segrheo::SolverSettings{}.scheme;
  std::string grid = segrheo::SolverSettings{}.grid;
  double stretching = 1.0;  // clustered only
  int cells = segrheo::SolverSettings{}.cells;
  double rtol = segrheo::SolverSettings{}.rtol;
  double atol = segrheo::SolverSettings{}.atol;
  double steady_tolerance = segrheo::SolverSettings{}.steady_tolerance;
};

// cases/fig2a_quadratic.yaml with solver.method: transient and the settings given, and
// diffusion.b replaced when b > 0, as --set overrides of the file (load_case_file).
segrheo::Case fig2a_case(const TransientSettings& s, double b = 0.0);

// The path of cases/fig2a_quadratic.yaml in the source tree.
std::string fig2a_path();
// The same relative to the repository root, for headers: "cases/fig2a_quadratic.yaml".
std::string fig2a_label();

// bench/results in the source tree, where the committed tables and charts live.
std::string results_dir();
// A temporary directory for --quick runs (made if missing): $TMPDIR/segrheo-bench-quick.
std::string quick_output_dir();

// Seconds on std::chrono::steady_clock since an arbitrary origin.
double now_seconds();

double median(std::vector<double> v);

// The processors this process may run on (its affinity mask as started, e.g. under taskset),
// with the mask itself in `mask`; empty if it cannot be read.
std::vector<int> allowed_processors(cpu_set_t& mask);
// Pins the calling thread to one processor (cpu >= 0) or gives it back `whole`; throws
// std::runtime_error.
void pin_calling_thread(int cpu, const cpu_set_t& whole);

// "# key: value" lines: command, date (UTC), source (git commit), machine (nproc, uname -m, CPU
// model from /proc/cpuinfo), load average; each line starts with "# ".
std::string provenance_header(int argc, char** argv);

// A summary value, or NaN when the result has none (e.g. no Eq. 7 comparison before steady state).
double summary_or_nan(const segrheo::SolverResult& r, const std::string& key);

// "# load average at WHEN: l1 l5 l15\n", or "" when unavailable.
std::string load_average_line(const std::string& when);

// The command line as typed (arguments joined by spaces).
std::string command_line(int argc, char** argv);

// Makes the parent directory of `path` and writes `text` to it; throws std::runtime_error.
void write_file(const std::string& path, const std::string& text);

// The options the studies share: --reps R (>= 1), --out FILE, --quick. nullopt, after a usage
// line on stderr, for anything else.
struct StudyOptions {
  int reps = 7;
  bool quick = false;
  std::string out;
};
std::optional<StudyOptions> parse_study_options(int argc, char** argv, int default_reps);

// printf-style formatting into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace bench
