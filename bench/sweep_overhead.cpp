// What a sweep costs beyond its solves: 100 closed-form points of the Fig. 2(a) case
// (cases/fig2a_quadratic.yaml over f_T = 0.1:0.9:10 x theta = 22:28:10), timed as
//   solve     100 x segrheo::solve_case on cases loaded once (the solver alone, no I/O),
//   load      100 x load_case_text with the point's --set values (reading and validation),
//   sweep_j1  segrheo::run_sweep with one job (load, solve, write every point's directory,
//   sweep.csv), sweep_j2  the same with two jobs,
// side by side in each of R rounds (order rotated), medians reported. The per-point overhead is
// (sweep_j1 - solve) / 100. Writes bench/results/sweep_overhead.csv (--out FILE).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/sweep.hpp"

namespace {

namespace fs = std::filesystem;

segrheo::SweepPlan plan() {
  segrheo::SweepPlan p;
  p.axes.push_back(segrheo::parse_sweep_axis("mixture.large_fraction=0.1:0.9:10"));
  p.axes.push_back(segrheo::parse_sweep_axis("flow.inclination_deg=22:28:10"));
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 7;
  std::string out = bench::results_dir() + "/sweep_overhead.csv";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc) {
      reps = std::max(1, std::stoi(argv[++i]));
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--quick") {
      reps = 1;
      out = bench::quick_output_dir() + "/sweep_overhead.csv";
    } else {
      std::fprintf(stderr, "usage: bench_sweep_overhead [--reps R] [--out FILE] [--quick]\n");
      return 64;
    }
  }
  const std::string header = bench::provenance_header(argc, argv);
  const std::string case_path = bench::fig2a_path();
  const std::string text = segrheo::read_case_file(case_path);
  const auto points = segrheo::sweep_points(plan());
  const std::size_t n = points.size();
  std::vector<segrheo::Case> cases;
  for (const auto& p : points)
    cases.push_back(segrheo::load_case_text(text, case_path, p.settings).value);
  const fs::path scratch = fs::path(bench::quick_output_dir()) / "sweep_overhead";

  const auto time_solves = [&] {
    const double t0 = bench::now_seconds();
    for (const auto& c : cases) (void)segrheo::solve_case(c);
    return bench::now_seconds() - t0;
  };
  const auto time_loads = [&] {
    const double t0 = bench::now_seconds();
    for (const auto& p : points) (void)segrheo::load_case_text(text, case_path, p.settings);
    return bench::now_seconds() - t0;
  };
  const auto time_sweep = [&](int jobs) {
    segrheo::SweepOptions o;
    o.directory = (scratch / (jobs == 1 ? "j1" : "j2")).string();
    o.jobs = jobs;
    o.plot = false;
    o.restart = true;
    fs::remove_all(o.directory);
    const double t0 = bench::now_seconds();
    const auto report = segrheo::run_sweep(case_path, plan(), o);
    const double t = bench::now_seconds() - t0;
    if (report.ok != n) throw std::runtime_error("a point of the benchmark sweep failed");
    return t;
  };
  (void)time_solves();  // warm-up
  (void)time_sweep(1);
  std::vector<std::vector<double>> times(4);
  for (int r = 0; r < reps; ++r) {
    for (int k = 0; k < 4; ++k) {
      const int which = (k + r) % 4;
      const double t = which == 0   ? time_solves()
                       : which == 1 ? time_loads()
                       : which == 2 ? time_sweep(1)
                                    : time_sweep(2);
      times[static_cast<std::size_t>(which)].push_back(t);
    }
  }
  const char* names[] = {"solve", "load", "sweep_j1", "sweep_j2"};
  const double solve = bench::median(times[0]);
  std::string csv = header;
  csv += bench::format(
      "# %zu closed-form points (solver.points 201), %d rounds; seconds are "
      "medians over the rounds, per_point = seconds / points\n",
      n, reps);
  csv += "# columns: what, seconds [s], per_point [ms], min_seconds [s]\n";
  csv += "what,seconds,per_point_ms,min_seconds\n";
  for (int k = 0; k < 4; ++k) {
    const auto& v = times[static_cast<std::size_t>(k)];
    const double m = bench::median(v);
    csv += bench::format("%s,%.6g,%.4g,%.6g\n", names[k], m, 1e3 * m / static_cast<double>(n),
                         *std::min_element(v.begin(), v.end()));
    std::printf("%-9s %8.4f s  %7.3f ms per point\n", names[k], m,
                1e3 * m / static_cast<double>(n));
  }
  const double sweep1 = bench::median(times[2]);
  const double sweep2 = bench::median(times[3]);
  std::printf("overhead of the sweep beyond the solves: %.3f ms per point; two jobs: %.2fx\n",
              1e3 * (sweep1 - solve) / static_cast<double>(n), sweep1 / sweep2);
  csv += bench::format(
      "# overhead (sweep_j1 - solve) / points = %.4g ms; sweep_j1 / sweep_j2 = "
      "%.3g\n",
      1e3 * (sweep1 - solve) / static_cast<double>(n), sweep1 / sweep2);
  csv += bench::load_average_line("end");
  bench::write_file(out, csv);
  fs::remove_all(scratch);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
