// Work precision of the solution methods on the Fig. 2(a) case (sg_logmean, uniform grid): the
// steady profile's max error against Eq. 7 at the cell centres against the median wall time of
// segrheo::solve_case, for
//   ida                 IDA from the well-mixed start to the detected steady state, no finish
//                       (the transient run as it was before RODAS3 and the Newton finish)
//   ida+newton          the same with the Newton finish
//   rodas3+newton       RODAS3 with the Newton finish (the default transient)
//   steady              Newton on the steady finite-volume problem
//   steady+richardson   the same on N and 3N cells, extrapolated
//   closed_form         Eq. 7 itself with its velocity profile (201 points; error 0 by definition)
// with N in {25, 50, 100, 200, 400} and, for the transients, rtol in {1e-3, 1e-4, 1e-5, 1e-6}.
// The configurations are timed round-robin (one call of each per round, R rounds), so that a slow
// spell of the shared machine hits them all alike.
//
//   bench_methods_work_precision [--reps R] [--out FILE] [--quick]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "segrheo/study/case_runner.hpp"

namespace {

struct Config {
  std::string method;
  int cells = 0;
  double rtol = std::numeric_limits<double>::quiet_NaN();
  segrheo::Case c;
  std::vector<double> wall;
  double max_error = std::numeric_limits<double>::quiet_NaN();
  double steps = std::numeric_limits<double>::quiet_NaN();  // IDA steps or Newton iterations
};

segrheo::Case make_case(const std::string& method, int cells, double rtol) {
  bench::TransientSettings s;
  s.cells = cells;
  if (!std::isnan(rtol)) s.rtol = rtol;
  segrheo::Case c = bench::fig2a_case(s);
  c.solver.newton_finish = method.ends_with("+newton");
  c.solver.integrator = method.starts_with("rodas3") ? "rodas3" : "ida";
  if (method == "steady" || method == "steady+richardson") {
    c.solver.method = "steady";
    c.solver.extrapolation = method == "steady+richardson" ? "richardson" : "none";
  }
  if (method == "closed_form") {
    c.solver.method = "closed_form";
    c.solver.points = 201;
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = bench::parse_study_options(argc, argv, 7);
  if (!options) return 64;
  const int reps = options->reps;
  const bool quick = options->quick;
  std::string out_path = options->out;
  if (out_path.empty())
    out_path =
        (quick ? bench::quick_output_dir() : bench::results_dir()) + "/work_precision_methods.csv";
  const std::string header = bench::provenance_header(argc, argv);
  const double start = bench::now_seconds();

  const std::vector<int> cells =
      quick ? std::vector<int>{25, 100} : std::vector<int>{25, 50, 100, 200, 400};
  const std::vector<double> rtols =
      quick ? std::vector<double>{1e-4} : std::vector<double>{1e-3, 1e-4, 1e-5, 1e-6};
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::vector<Config> configs;
  for (const std::string method : {"ida", "ida+newton", "rodas3+newton"})
    for (double rtol : rtols)
      for (int n : cells) configs.push_back({method, n, rtol, make_case(method, n, rtol), {}});
  for (const std::string method : {"steady", "steady+richardson"})
    for (int n : cells) configs.push_back({method, n, none, make_case(method, n, none), {}});
  configs.push_back({"closed_form", 201, none, make_case("closed_form", 100, none), {}});

  (void)segrheo::solve_case(configs.front().c);  // warm-up
  for (int round = 0; round < reps; ++round) {
    for (Config& k : configs) {
      const double t0 = bench::now_seconds();
      const segrheo::SolverResult r = segrheo::solve_case(k.c);
      k.wall.push_back(bench::now_seconds() - t0);
      if (round == 0) {
        k.max_error =
            k.method == "closed_form" ? 0.0 : bench::summary_or_nan(r, "max_error_vs_closed_form");
        k.steps = k.method.find("steady") == std::string::npos && k.method != "closed_form"
                      ? r.summary_value("steps")
                  : k.method == "closed_form" ? 0.0
                                              : r.summary_value("newton_iterations");
      }
    }
    std::fprintf(stderr, "round %d of %d done\n", round + 1, reps);
  }

  std::string csv = "# segrheo work precision of the methods: Fig. 2(a) case (" +
                    bench::fig2a_label() +
                    "), sg_logmean, uniform grid, well-mixed start for the transients\n";
  csv += header;
  csv += bench::load_average_line("end");
  csv += bench::format(
      "# %d rounds, each timing every configuration once (round-robin), after one warm-up solve\n",
      reps);
  csv +=
      "# method: ida (IDA to steady_tolerance 1e-8, no finish: the transient before RODAS3 and the "
      "Newton finish) | ida+newton | rodas3+newton (the default transient) | steady | "
      "steady+richardson | closed_form (201 points)\n"
      "# cells: N (closed_form: output points); rtol: IDA's (transients only)\n"
      "# median_seconds, min_seconds: wall time in s of segrheo::solve_case (one thread)\n"
      "# max_error: max |f_L - Eq. 7| at the cell centres (1, volume fraction)\n"
      "# steps: time steps (transients), Newton iterations (steady), 0 (closed form)\n";
  csv += "method,cells,rtol,median_seconds,min_seconds,max_error,steps\n";
  for (const Config& k : configs) {
    double low = k.wall.front();
    for (double w : k.wall) low = std::min(low, w);
    csv += bench::format("%s,%d,%.0e,%.6e,%.6e,%.6e,%.0f\n", k.method.c_str(), k.cells, k.rtol,
                         bench::median(k.wall), low, k.max_error, k.steps);
    std::printf("%-18s N = %3d rtol = %-6.0e median %8.3f ms (min %8.3f)  error %.3e  steps %.0f\n",
                k.method.c_str(), k.cells, k.rtol, 1e3 * bench::median(k.wall), 1e3 * low,
                k.max_error, k.steps);
  }
  bench::write_file(out_path, csv);
  std::printf("wrote %s (%.1f s)\n", out_path.c_str(), bench::now_seconds() - start);
  return 0;
}
