// Where the steady solver's paths hold (docs/theory.md, "Steady problem"): one parameter of the
// Fig. 2(a) case at a time, pushed towards where Newton's method has a hard time, for N = 100
// and 400 cells:
//   b      the diffusion constant down to A ~ 100 (sharp layers; f_0L below 1e-40),
//   f_T    near 0 and 1 (one species nearly alone),
//   k      near -1 (alpha's double pole in Eq. 7),
//   theta  up to within 0.1 deg of atan(mu_2) (the flow on the edge of accelerating),
// (points the case rules refuse, e.g. phi(I) <= 0 on a steep incline, are recorded as invalid)
// each solved by solver.method: steady (Newton from the well-mixed state, then from Eq. 7, then
// continuation, then the softened problem, then the pseudo-transient). Records which path found
// the steady state, its Newton iterations, steady residual, error against Eq. 7 and time, or the
// SolverError's message.
//
//   bench_steady_stability [--out FILE] [--quick]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/model/case_validation.hpp"
#include "segrheo/study/case_runner.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Point {
  std::string scan;
  double value;
  int cells;
  double a = kNaN, f_0l = kNaN, error = kNaN, residual = kNaN, iterations = kNaN, seconds = kNaN;
  std::string status, path;
};

// The first words of the note that names the path: "Newton from the well-mixed state", ...
std::string path_of(const segrheo::SolverResult& r) {
  for (const auto& note : r.notes) {
    const std::string prefix = "steady state by ";
    if (note.rfind(prefix, 0) == 0) {
      std::string p = note.substr(prefix.size());
      const auto cut = p.find(" (without it");
      if (cut != std::string::npos) p = p.substr(0, cut);
      return p;
    }
  }
  return "";
}

std::string csv_text(std::string s) {
  for (char& ch : s)
    if (ch == '"') ch = '\'';
  return "\"" + s + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string out_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--out" && i + 1 < argc) {
      out_path = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE] [--quick]\n", argv[0]);
      return 64;
    }
  }
  if (out_path.empty())
    out_path = (quick ? bench::quick_output_dir() : bench::results_dir()) + "/stability_steady.csv";
  const std::string header = bench::provenance_header(argc, argv);
  const double start = bench::now_seconds();

  const segrheo::Case base = [] {
    segrheo::Case c = bench::fig2a_case({});
    c.solver.method = "steady";
    return c;
  }();
  const double mu_2 = base.rheology.parameters.real("mu_2");
  const double theta_max = std::atan(mu_2) * 180.0 / 3.14159265358979323846;
  struct Scan {
    std::string name;
    std::vector<double> values;
  };
  std::vector<Scan> scans{
      {"b", {0.336, 0.084, 0.042, 0.021, 0.0105, 0.005, 0.0025, 0.00185, 0.001}},
      {"f_T", {0.005, 0.02, 0.1, 0.5, 0.9, 0.98, 0.995}},
      {"k", {-1.0, -0.999, -0.99, -0.9, -0.5, 0.0, 1.5, 5.0}},
      {"theta", {22.0, 25.0, 30.0, 35.0, 37.0, 38.0, 38.5, 39.0, theta_max - 0.5}},
  };
  const std::vector<int> cells = quick ? std::vector<int>{100} : std::vector<int>{100, 400};
  if (quick)
    for (auto& s : scans) s.values.resize(std::min<std::size_t>(s.values.size(), 3));

  std::vector<Point> points;
  for (const Scan& scan : scans)
    for (double v : scan.values)
      for (int n : cells) {
        segrheo::Case c = base;
        c.solver.cells = n;
        if (scan.name == "b") c.diffusion.parameters.reals["b"] = v;
        if (scan.name == "f_T") c.mixture.large_fraction = v;
        if (scan.name == "k") c.segregation.parameters.reals["k"] = v;
        if (scan.name == "theta") c.flow.inclination_deg = v;
        Point p{scan.name, v, n, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, "", ""};
        // A point the case rules refuse is not solved: the loader would refuse its file.
        const segrheo::CaseValidation rules = segrheo::validate_case(c);
        if (!rules.ok()) {
          p.status = "invalid";
          p.path = rules.errors.front().key + ": " + rules.errors.front().message;
          std::printf("%-6s %-9.4g N = %3d  invalid: %s\n", p.scan.c_str(), p.value, n,
                      p.path.c_str());
          points.push_back(p);
          continue;
        }
        try {
          segrheo::Case closed = c;
          closed.solver.method = "closed_form";
          closed.solver.points = 2;
          p.a = segrheo::solve_case(closed).summary_value("A");
        } catch (const std::exception&) {
        }
        const double t0 = bench::now_seconds();
        try {
          const segrheo::SolverResult r = segrheo::solve_case(c);
          p.seconds = bench::now_seconds() - t0;
          p.status = "ok";
          p.path = path_of(r);
          p.f_0l = r.summary_value("f_0L");
          p.error = bench::summary_or_nan(r, "max_error_vs_closed_form");
          p.residual = r.summary_value("steady_residual");
          p.iterations = r.summary_value("newton_iterations");
        } catch (const segrheo::SolverError& e) {
          p.seconds = bench::now_seconds() - t0;
          p.status = "solver_error";
          p.path = e.what();
        }
        std::printf(
            "%-6s %-9.4g N = %3d  A = %-9.3g %-12s %8.3f ms  iterations %-4.0f error %-9.2e "
            "residual %-9.1e f_0L %-9.2e %s\n",
            p.scan.c_str(), p.value, n, p.a, p.status.c_str(), 1e3 * p.seconds, p.iterations,
            p.error, p.residual, p.f_0l, p.path.c_str());
        std::fflush(stdout);
        points.push_back(p);
      }

  std::string csv = "# segrheo steady solver across hard cases: Fig. 2(a) case (" +
                    bench::fig2a_label() +
                    ") with solver.method: steady, one parameter varied at a time\n";
  csv += header;
  csv += bench::load_average_line("end");
  csv += bench::format("# theta_max = atan(mu_2) = %.4f deg (mu_2 = %.6g)\n", theta_max, mu_2);
  csv +=
      "# scan: the parameter varied (b [1], f_T [1], k [1], theta [deg]); value; cells: N\n"
      "# A: Eq. 7's segregation number [1]; status: ok | invalid (refused by the case rules) | "
      "solver_error; path: the path that found "
      "the steady state, or the SolverError\n"
      "# seconds: wall time of solve_case [s]; newton_iterations [1]; steady_residual: max "
      "|df/dt| [1/sqrt(d_S/g)]; max_error: max |f_L - Eq. 7| at the cell centres [1]; f_0L [1]\n";
  csv +=
      "scan,value,cells,A,status,seconds,newton_iterations,steady_residual,max_error,f_0L,path\n";
  for (const Point& p : points)
    csv += bench::format("%s,%.6g,%d,%.6g,%s,%.6e,%.0f,%.3e,%.3e,%.6e,%s\n", p.scan.c_str(),
                         p.value, p.cells, p.a, p.status.c_str(), p.seconds, p.iterations,
                         p.residual, p.error, p.f_0l, csv_text(p.path).c_str());
  bench::write_file(out_path, csv);
  std::printf("wrote %s (%.1f s)\n", out_path.c_str(), bench::now_seconds() - start);
  return 0;
}
