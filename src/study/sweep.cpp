#include "segrheo/study/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/gnuplot_plot.hpp"
#include "segrheo/io/staged_output.hpp"
#include "segrheo/io/summary_reader.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/sweep_files.hpp"

namespace segrheo {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

CaseOverrides point_settings(const CaseOverrides& settings, const SweepPoint& p) {
  CaseOverrides all = settings;
  all.insert(all.end(), p.settings.begin(), p.settings.end());
  return all;
}

// The rms of a finished point against the reference, as `segrheo compare RUN_DIR` takes it (the
// case's layer height). A point whose scene is not the reference's is not compared, and says so.
void add_rms(SweepPointResult& r, const fs::path& point_dir, const SweepOptions& options) {
  if (options.reference == nullptr || r.status != "ok") return;
  try {
    CompareOptions compare;
    compare.range = options.range;
    const auto c = compare_run_directory(point_dir.string(), *options.reference, compare);
    r.summary.push_back(
        {"f_L_rms", c.comparison.f_L.rms, "1", "rms of f_L against the reference, over its bins"});
    if (c.comparison.u)
      r.summary.push_back({"u_rms", c.comparison.u->rms, "sqrt(g d_S)",
                           "rms of u against the reference, over its bins"});
  } catch (const std::exception& e) {
    r.warnings.push_back(r.point.name + ": not compared with the reference: " + e.what());
  }
}

// A point's finished result, read back from its directory (summary.yaml is written last of
// the files a run commits at once, so its presence means the directory is whole).
SweepPointResult finished_point(const SweepPoint& p, const fs::path& dir,
                                const SweepOptions& options) {
  SweepPointResult r{p, "ok", true, {}, read_summary_yaml((dir / "summary.yaml").string()), {}};
  add_rms(r, dir, options);
  return r;
}

void count(SweepReport& report) {
  report.ok = report.invalid = report.failed = report.resumed = 0;
  for (const auto& p : report.points) {
    report.ok += p.status == "ok" ? 1 : 0;
    report.invalid += p.status == "invalid" ? 1 : 0;
    report.failed += p.status == "failed" ? 1 : 0;
    report.resumed += p.resumed ? 1 : 0;
  }
}

// sweep.csv, and sweep.gp with its PNGs, through `write` (a staged or a plain directory).
template <class Write>
void write_table_and_plots(SweepReport& report, const std::string& case_path,
                           const SweepOptions& options, const fs::path& plot_dir, Write write) {
  write("sweep.csv", sweep_csv(report, case_path));
  if (!options.plot) return;
  const auto& quantities =
      options.plot_quantities.empty() ? kSweepPlotDefaults : options.plot_quantities;
  const std::string script =
      sweep_plot_script(report, quantities, "sweep of " + fs::path(case_path).filename().string());
  if (script.empty()) {
    report.notices.push_back(
        "no plots: the first swept key is not numeric, or no point has the "
        "quantities to plot");
    return;
  }
  write("sweep.gp", script);
  const std::string notice = render_plots(plot_dir, "sweep.gp");
  if (!notice.empty()) report.notices.push_back(notice);
}

// Every point read as the case file with its values (a millisecond each), before any runs.
struct LoadedPoints {
  std::vector<std::optional<Case>> cases;
  std::vector<std::string> refused;  // the ConfigError of a point the case refuses, else ""
  std::vector<std::vector<std::string>> warnings;
  std::optional<ConfigError> first_refusal;
  std::size_t refusals = 0;
};

LoadedPoints load_points(const std::string& text, const std::string& case_path,
                         const std::vector<SweepPoint>& points, const CaseOverrides& settings) {
  LoadedPoints out;
  out.cases.resize(points.size());
  out.refused.resize(points.size());
  out.warnings.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    try {
      auto loaded = load_case_text(text, case_path, point_settings(settings, points[i]));
      out.cases[i] = std::move(loaded.value);
      out.warnings[i] = std::move(loaded.warnings);
    } catch (const ConfigError& e) {
      out.refused[i] = e.what();
      ++out.refusals;
      if (!out.first_refusal) out.first_refusal = e;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> refused_sweep_points(const std::string& case_path, const SweepPlan& plan,
                                              const CaseOverrides& settings) {
  const auto points = sweep_points(plan);
  const auto loaded = load_points(read_case_file(case_path), case_path, points, settings);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!loaded.cases[i]) out.push_back(points[i].name + ": " + loaded.refused[i]);
  return out;
}

SweepReport run_sweep(const std::string& case_path, const SweepPlan& plan,
                      const SweepOptions& options) {
  const auto start = Clock::now();
  const auto points = sweep_points(plan);
  const std::string text = read_case_file(case_path);
  (void)load_case_text(text, case_path, options.settings);  // the case itself, before any point

  // A point the case refuses is recorded; when the case refuses them all (a misspelt key),
  // nothing is run and the first point's error is thrown.
  const LoadedPoints loaded = load_points(text, case_path, points, options.settings);
  if (loaded.refusals == points.size()) throw *loaded.first_refusal;
  const auto& cases = loaded.cases;
  const auto& refused = loaded.refused;
  const auto& warnings = loaded.warnings;

  StagedOutput out(options.directory, Staging::keep);
  const std::string plan_text =
      sweep_plan_yaml(SweepRecord{case_path, options.settings, plan}, points.size());
  const bool interrupted = fs::exists(out.staged("sweep.yaml"));
  if (interrupted && (read_text_file(out.staged("sweep.yaml")) != plan_text ||
                      read_text_file(out.staged("case.yaml")) != text)) {
    if (!options.restart)
      throw std::runtime_error(out.staging().string() +
                               " holds an interrupted sweep of another plan or case file: run "
                               "that sweep again to finish it, or pass --restart to discard it");
  }
  if (!interrupted || options.restart) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(out.staging())) fs::remove_all(entry, ec);
  }
  fs::create_directories(out.staged("points"));
  out.write("case.yaml", text);
  out.write("sweep.yaml", plan_text);

  SweepReport report;
  report.directory = out.directory().string();
  report.zip = plan.zip;
  for (const auto& axis : plan.axes) report.axis_keys.push_back(axis.key);
  report.points.resize(points.size());

  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto run_point = [&](std::size_t i) {
    const fs::path dir = out.staged("points") / points[i].name;
    SweepPointResult r{points[i], "invalid", false, refused[i], {}, warnings[i]};
    if (!cases[i]) return r;
    try {
      std::error_code ec;
      if (fs::exists(dir / "summary.yaml", ec)) return finished_point(points[i], dir, options);
      RunOptions run;
      run.output_directory = dir.string();
      run.plot = false;
      const auto ran = run_case(*cases[i], run);
      r.status = "ok";
      r.error.clear();
      r.summary = ran.result.summary;
      r.summary.push_back({"run_time", ran.run_seconds, "s", "wall time of the solve"});
      add_rms(r, dir, options);
    } catch (const std::exception& e) {
      r.status = "failed";
      r.error = e.what();
    } catch (...) {
      r.status = "failed";
      r.error = "unknown error";
    }
    return r;
  };
  const auto work = [&] {
    for (std::size_t i = next++; i < points.size(); i = next++) {
      report.points[i] = run_point(i);
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (options.progress)
        options.progress(
            {done, points.size(), points[i].name, report.points[i].status, seconds_since(start)});
    }
  };
  {
    const std::size_t jobs = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::max(1, options.jobs)), 1, points.size());
    std::vector<std::jthread> pool;
    for (std::size_t j = 1; j < jobs; ++j) pool.emplace_back(work);
    work();
  }  // the pool joins here
  count(report);
  write_table_and_plots(report, case_path, options, out.staging(),
                        [&](const std::string& name, const std::string& t) { out.write(name, t); });
  out.commit();
  report.wall_seconds = seconds_since(start);
  return report;
}

std::size_t emit_sweep(const std::string& case_path, const SweepPlan& plan,
                       const CaseOverrides& settings, const std::string& directory) {
  const auto points = sweep_points(plan);
  const std::string text = read_case_file(case_path);
  (void)load_case_text(text, case_path, settings);
  StagedOutput out(directory);
  fs::create_directories(out.staged("cases"));
  fs::create_directories(out.staged("points"));  // where the tasks' runs land
  for (const auto& p : points) {
    // A point the case refuses is an error here: a cluster job should not be spent on it.
    Case c = load_case_text(text, case_path, point_settings(settings, p)).value;
    out.write("cases/" + p.name + ".yaml", resolved_case_yaml(c, "../points/" + p.name));
  }
  out.write("case.yaml", text);
  out.write("sweep.yaml", sweep_plan_yaml(SweepRecord{case_path, settings, plan}, points.size()));
  out.write("job_array.sh", job_array_script(case_path, points.size()));
  fs::permissions(out.staged("job_array.sh"),
                  fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  out.commit();
  return points.size();
}

SweepReport collect_sweep(const std::string& directory, const SweepOptions& options) {
  const auto start = Clock::now();
  const fs::path dir(directory);
  const SweepRecord record = read_sweep_plan((dir / "sweep.yaml").string());
  const auto points = sweep_points(record.plan);
  SweepReport report;
  report.directory = directory;
  report.zip = record.plan.zip;
  for (const auto& axis : record.plan.axes) report.axis_keys.push_back(axis.key);
  for (const auto& p : points) {
    const fs::path point_dir = dir / "points" / p.name;
    std::error_code ec;
    if (fs::exists(point_dir / "summary.yaml", ec)) {
      auto r = finished_point(p, point_dir, options);
      r.resumed = false;
      report.points.push_back(std::move(r));
    } else {
      report.points.push_back({p, "missing", false, "no result in points/" + p.name, {}, {}});
    }
  }
  count(report);
  write_table_and_plots(
      report, record.case_path, options, dir,
      [&](const std::string& name, const std::string& t) { write_text_file(dir / name, t); });
  report.wall_seconds = seconds_since(start);
  return report;
}

}  // namespace segrheo
