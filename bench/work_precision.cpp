// Work-precision study on the Fig. 2(a) case: for every face-flux scheme x grid x cells x rtol,
// the transient solver runs from a well-mixed start to the detected steady state; the max error
// of the steady state against Eq. 7 (at the cell centres) is set against the wall time of
// segrheo::solve_case, timed R times (median and min reported). Prints the default method's line
// (the library's SolverSettings: sg_logmean, uniform, 100 cells, its default rtol), the same at
// rtol 1e-5, and the fastest configuration with max error <= 1e-4.
//
//   bench_work_precision [--reps R] [--out FILE] [--quick]
//
// --quick runs only N in {25, 100} and rtol in {1e-4, 1e-5} (a smoke test of the program) and
// writes, unless --out says otherwise, into a temporary directory, not into bench/results/.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/study/case_runner.hpp"

namespace {

// A run counts as out of bounds (a failure) beyond these.
constexpr double kLowerSlack = 1e-6;
constexpr double kUpperSlack = 1e-3;
constexpr double kTargetError = 1e-4;
constexpr double kTargetSeconds = 0.020;

struct Row {
  bench::TransientSettings settings;
  std::vector<double> wall;   // steady_clock around solve_case, s
  std::vector<double> solve;  // the summary's solve_seconds (IDA alone), s
  double max_error = std::numeric_limits<double>::quiet_NaN();
  double ida_steps = std::numeric_limits<double>::quiet_NaN();
  double f_min = std::numeric_limits<double>::quiet_NaN();
  double f_max = std::numeric_limits<double>::quiet_NaN();
  double t_final = std::numeric_limits<double>::quiet_NaN();
  std::string status;
  std::string message;  // the SolverError, if any

  [[nodiscard]] bool ok() const { return status == "ok"; }
  [[nodiscard]] double median_wall() const { return bench::median(wall); }
  [[nodiscard]] double min_wall() const { return *std::min_element(wall.begin(), wall.end()); }
};

// One timed call of solve_case; fills the result fields of `row` from the first call.
void run_once(const segrheo::Case& c, Row& row) {
  const double start = bench::now_seconds();
  try {
    const segrheo::SolverResult r = segrheo::solve_case(c);
    row.wall.push_back(bench::now_seconds() - start);
    row.solve.push_back(r.summary_value("solve_seconds"));
    if (!row.status.empty()) return;
    row.max_error = bench::summary_or_nan(r, "max_error_vs_closed_form");  // steady runs only
    row.ida_steps = r.summary_value("steps");
    row.f_min = r.summary_value("f_min");
    row.f_max = r.summary_value("f_max");
    row.t_final = r.summary_value("t_final");
    if (r.summary_value("steady") != 1.0)
      row.status = "not_steady";
    else if (row.f_min < -kLowerSlack || row.f_max > 1.0 + kUpperSlack)
      row.status = "out_of_bounds";
    else
      row.status = "ok";
  } catch (const segrheo::SolverError& e) {
    row.wall.push_back(bench::now_seconds() - start);
    row.solve.push_back(std::numeric_limits<double>::quiet_NaN());
    if (row.status.empty()) {
      row.status = "solver_error";
      row.message = e.what();
    }
  }
}

std::string describe(const Row& r) {
  const auto& s = r.settings;
  return bench::format(
      "%-11s %-9s N = %3d rtol = %.0e: median %8.3f ms (min %8.3f ms), "
      "max error %.3e, %5.0f IDA steps, %s",
      s.scheme.c_str(), s.grid.c_str(), s.cells, s.rtol, 1e3 * r.median_wall(), 1e3 * r.min_wall(),
      r.max_error, r.ida_steps, r.status.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = bench::parse_study_options(argc, argv, 7);
  if (!options) return 64;
  const int reps = options->reps;
  const bool quick = options->quick;
  std::string out_path = options->out;
  if (out_path.empty())  // a --quick run must not overwrite the committed results
    out_path = (quick ? bench::quick_output_dir() : bench::results_dir()) + "/work_precision.csv";
  const std::string header = bench::provenance_header(argc, argv);
  const double start = bench::now_seconds();

  const std::vector<std::string> schemes{"sg_logmean", "sg_harmonic", "upwind", "central"};
  const std::vector<std::string> grids{"uniform", "clustered"};
  const std::vector<int> cells =
      quick ? std::vector<int>{25, 100} : std::vector<int>{25, 50, 100, 200, 400};
  const std::vector<double> rtols =
      quick ? std::vector<double>{1e-4, 1e-5} : std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7};

  // Warm-up: one untimed solve of the default case (page faults, lazy symbol binding).
  (void)segrheo::solve_case(bench::fig2a_case({}));

  std::vector<Row> rows;
  for (const auto& scheme : schemes)
    for (const auto& grid : grids)
      for (double rtol : rtols)
        for (int n : cells) {
          Row row;
          row.settings.scheme = scheme;
          row.settings.grid = grid;
          row.settings.cells = n;
          row.settings.rtol = rtol;
          const segrheo::Case c = bench::fig2a_case(row.settings);
          run_once(c, row);
          // A SolverError is not repeated (it may take max_steps to appear); every other run is.
          if (row.status != "solver_error")
            for (int k = 1; k < reps; ++k) run_once(c, row);
          std::printf("%s\n", describe(row).c_str());
          if (!row.message.empty()) std::printf("    %s\n", row.message.c_str());
          std::fflush(stdout);
          rows.push_back(std::move(row));
        }

  std::string csv = "# segrheo work-precision study: Fig. 2(a) case (" + bench::fig2a_label() +
                    " with solver.method: transient), quasi-steady momentum,\n"
                    "# well-mixed start (f_L = 0.5) run to the detected steady state.\n";
  csv += header;
  csv += bench::load_average_line("end");
  const bench::TransientSettings lib;
  csv +=
      bench::format("# default method (segrheo::SolverSettings): %s, %s grid, %d cells, rtol %g\n",
                    lib.scheme.c_str(), lib.grid.c_str(), lib.cells, lib.rtol);
  csv += bench::format(
      "# settings: atol 1e-10, steady_tolerance 1e-8 (max |df/dt| in 1/sqrt(d_S/g)), clustered "
      "stretching 1.0; %d timed repetitions per configuration after one global warm-up run\n",
      reps);
  csv +=
      "# timing: median_seconds, min_seconds: wall time in s of the whole segrheo::solve_case call"
      " (closures, grid, IDA setup,\n"
      "#   time stepping to the steady state, profile and the Eq. 7 comparison), by "
      "std::chrono::steady_clock, one thread;\n"
      "#   median_solve_seconds: the median of the summary's solve_seconds (IDA stepping alone)\n"
      "# max_error: max |f_L - Eq. 7| over the cell centres at the end of the run (1, volume "
      "fraction)\n"
      "# ida_steps: IDA internal steps; f_min, f_max: extremes of f_L over the recorded times; "
      "t_final: end time, sqrt(d_S/g)\n"
      "# status: ok | not_steady (t_end reached) | out_of_bounds (f_min < -1e-6 or f_max > 1 + "
      "1e-3) | solver_error (SolverError;\n"
      "#   timed once, not repeated)\n";
  csv +=
      "scheme,grid,cells,rtol,median_seconds,min_seconds,max_error,ida_steps,status,"
      "median_solve_seconds,f_min,f_max,t_final\n";
  for (const Row& r : rows) {
    const auto& s = r.settings;
    csv += bench::format("%s,%s,%d,%.0e,%.6e,%.6e,%.6e,%.0f,%s,%.6e,%.9g,%.9g,%.6g\n",
                         s.scheme.c_str(), s.grid.c_str(), s.cells, s.rtol, r.median_wall(),
                         r.min_wall(), r.max_error, r.ida_steps, r.status.c_str(),
                         bench::median(r.solve), r.f_min, r.f_max, r.t_final);
  }
  bench::write_file(out_path, csv);

  std::printf("\nwrote %s\n", out_path.c_str());
  // The default method is the library's (segrheo::SolverSettings); the reference point at rtol 1e-5
  // is kept from when that was the default.
  const bench::TransientSettings def;
  auto find = [&](double rtol) -> const Row* {
    for (const Row& r : rows) {
      const auto& s = r.settings;
      if (s.scheme == def.scheme && s.grid == def.grid && s.cells == def.cells && s.rtol == rtol)
        return &r;
    }
    return nullptr;
  };
  std::vector<double> reported{def.rtol};
  if (def.rtol != 1e-5) reported.push_back(1e-5);
  for (double rtol : reported) {
    const Row* r = find(rtol);
    if (r == nullptr) continue;
    std::printf("%s %s\n",
                rtol == def.rtol ? "default method:  " : "rtol 1e-5:       ", describe(*r).c_str());
    const bool met = r->ok() && r->max_error <= kTargetError && r->median_wall() <= kTargetSeconds;
    std::printf("  target (max error <= 1e-4 in <= 20 ms median): %s\n", met ? "met" : "NOT met");
  }
  const Row* fastest = nullptr;
  for (const Row& r : rows)
    if (r.ok() && r.max_error <= kTargetError &&
        (fastest == nullptr || r.median_wall() < fastest->median_wall()))
      fastest = &r;
  if (fastest != nullptr)
    std::printf("fastest <= 1e-4:  %s\n", describe(*fastest).c_str());
  else
    std::printf("fastest <= 1e-4:  none of the configurations reaches max error <= 1e-4\n");
  std::printf("total wall time %.1f s\n", bench::now_seconds() - start);
  return 0;
}
