// segrheo command-line program: subcommands over the library; no physics here.
//   segrheo check CASE.yaml                 validate a case file
//   segrheo run CASE.yaml [--out DIR] [--no-plot]
// Exit status: 0 success, 1 bad case file, 2 solver failure, 3 I/O failure, 64 bad usage.
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <string>

#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/case_runner.hpp"
#include "segrheo/io/result_writer.hpp"

namespace {

enum Exit { kOk = 0, kBadCase = 1, kSolver = 2, kIo = 3, kUsage = 64 };

segrheo::LoadedCase load(const std::string& path) {
  segrheo::LoadedCase loaded = segrheo::load_case_file(path);
  for (const auto& w : loaded.warnings) std::cerr << "warning: " << w << "\n";
  return loaded;
}

}  // namespace

namespace {

int run_cli(int argc, char** argv) {
  CLI::App app{
      "segrheo: size segregation and rheology of granular chute flows "
      "(force-based theory of Tripathi et al., PRE 103, L031301, 2021)"};
  app.require_subcommand(1);

  std::string check_path;
  auto* check = app.add_subcommand("check", "Validate a case file and report every problem");
  check->add_option("case", check_path, "case file (YAML)")->required();

  std::string run_path;
  std::string out_dir;
  bool no_plot = false;
  auto* run = app.add_subcommand("run", "Run a case and write its output directory");
  run->add_option("case", run_path, "case file (YAML)")->required();
  run->add_option("--out", out_dir, "output directory (overrides output.directory)");
  run->add_flag("--no-plot", no_plot, "do not call gnuplot");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsage;
  }

  try {
    if (*check) {
      const auto loaded = load(check_path);
      std::cout << check_path << ": ok (" << loaded.value.solver.method << ", "
                << loaded.value.segregation.model << " segregation)\n";
      return kOk;
    }
    const auto loaded = load(run_path);
    segrheo::RunOptions options;
    if (!out_dir.empty()) options.output_directory = out_dir;
    if (no_plot) options.plot = false;
    // Progress of long transients on stderr, at most every 2 s of wall time.
    auto last = std::chrono::steady_clock::now();
    const auto started = last;
    options.progress = [&](double t, double t_end, long steps) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::seconds(2)) return;
      last = now;
      const double wall = std::chrono::duration<double>(now - started).count();
      std::cerr << "progress: t = " << t << " of t_end = " << t_end << ", " << steps << " steps, "
                << wall << " s\n";
    };
    const auto report = segrheo::run_case(loaded.value, options);
    std::cout << "segrheo run " << run_path << " (" << loaded.value.solver.method << ")\n"
              << segrheo::summary_text(report.result, report.run_seconds)
              << "  output: " << report.output_directory << "/\n";
    for (const auto& n : report.notices) std::cout << "notice: " << n << "\n";
    return kOk;
  } catch (const segrheo::ConfigError& e) {
    for (const auto& issue : e.issues()) std::cerr << "error: " << issue.to_string() << "\n";
    return kBadCase;
  } catch (const segrheo::SolverError& e) {
    std::cerr << "error: solver: " << e.what() << "\n";
    return kSolver;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kIo;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {  // nothing escapes main, not even from CLI11's set-up
    std::cerr << "error: " << e.what() << "\n";
    return kIo;
  }
}
