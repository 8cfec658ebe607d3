#include "segrheo/io/case_runner.hpp"

#include <chrono>

#include "segrheo/analytic/closed_form_solver.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/gnuplot_plot.hpp"
#include "segrheo/io/result_writer.hpp"
#include "segrheo/io/staged_output.hpp"

namespace segrheo {

SolverResult solve_case(const Case& c) {
  const Closures closures = build_closures(c);
  if (c.solver.method == "closed_form") return solve_closed_form(c, closures);
  throw SolverError("solver.method '" + c.solver.method + "' is not available");
}

RunReport run_case(const Case& c, const RunOptions& options) {
  Case resolved = c;
  if (options.output_directory) resolved.output.directory = *options.output_directory;
  if (options.plot) resolved.output.plot = *options.plot;

  RunReport report;
  report.output_directory = resolved.output.directory;
  StagedOutput out(resolved.output.directory);

  const auto start = std::chrono::steady_clock::now();
  report.result = solve_case(resolved);
  report.run_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  out.write("profile.csv", profile_csv(report.result.profile, resolved));
  out.write("case.resolved.yaml", resolved_case_yaml(resolved));
  out.write("summary.yaml", summary_yaml(report.result, resolved, report.run_seconds));
  if (resolved.output.plot) {
    out.write("plot.gp", profile_plot_script(resolved.source));
    const std::string notice = render_plots(out.staged(""), "plot.gp");
    if (!notice.empty()) report.notices.push_back(notice);
  }
  out.commit();
  return report;
}

}  // namespace segrheo
