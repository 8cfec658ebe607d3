// segrheo command-line program: subcommands over the library; no physics here.
//   segrheo check CASE.yaml [--set KEY=VALUE ...]   validate a case file
//   segrheo run CASE.yaml [--out DIR] [--no-plot] [--set KEY=VALUE ...]
//   segrheo calibrate DEM_CASE.yaml [--out DIR] [--resume | --restart] [--threads N]
//                     [--cycles N] [--stop-after N] [--set KEY=VALUE ...]
//   segrheo compare CASE|RUN_DIR|DEM_RUN REFERENCE [--out DIR] [range and steadiness options]
//   segrheo fit CASE REFERENCE --free KEY[,KEY...] [--on f_L|f_L,u] [--out DIR] [...]
//   segrheo sweep CASE --over KEY=V1,V2,... [--over ...] [--zip] [--jobs N] [--out DIR] [...]
//   segrheo sweep CASE --over ... --emit DIR;  segrheo sweep --collect DIR
//   segrheo help [TOPIC]                    the case format by topic (docs/case-format.md)
//   segrheo dem export-lammps DEM_CASE.yaml --out DIR
//   segrheo dem analyse-lammps DEM_CASE.yaml RUN_DIR [--out DIR]
// Exit status: 0 success, 1 bad case file, 2 solver failure, 3 I/O failure, 64 bad usage.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "help_text.hpp"
#include "segrheo/calibrate/calibration_run.hpp"
#include "segrheo/calibrate/dem_case_loader.hpp"
#include "segrheo/calibrate/lammps_calibration.hpp"
#include "segrheo/calibrate/lammps_case_export.hpp"
#include "segrheo/calibrate/mixture_run_reader.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/result_writer.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/study/case_parameters.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/compare_case.hpp"
#include "segrheo/study/reference_agreement.hpp"
#include "segrheo/study/sweep.hpp"
#include "segrheo/version.hpp"

namespace {

enum Exit { kOk = 0, kBadCase = 1, kSolver = 2, kIo = 3, kUsage = 64 };

// "--threads: must be a whole number >= 1" rather than CLI11's range text with a 300-digit
// upper bound.
CLI::Validator at_least_one() {
  return CLI::Validator(
      [](std::string& value) {
        try {
          std::size_t used = 0;
          const long v = std::stol(value, &used);
          if (used == value.size() && v >= 1) return std::string();
        } catch (const std::exception&) {
        }
        return "must be a whole number >= 1 (got '" + value + "')";
      },
      "INT >= 1");
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& value) {
        try {
          std::size_t used = 0;
          const double v = std::stod(value, &used);
          if (used == value.size() && v > 0.0 && std::isfinite(v)) return std::string();
        } catch (const std::exception&) {
        }
        return "must be a number > 0 (got '" + value + "')";
      },
      "NUMBER > 0");
}

// --set KEY=VALUE arguments; one that is not of that form is a usage error.
segrheo::CaseOverrides overrides_of(const std::vector<std::string>& set) {
  segrheo::CaseOverrides out;
  for (const auto& text : set) {
    try {
      out.push_back(segrheo::parse_case_override(text));
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--set", "'" + text + "': " + e.what());
    }
  }
  return out;
}

constexpr const char* kSetHelp =
    "KEY=VALUE: a case value set before it is read, as if the file said it (repeatable; dotted "
    "keys as in the file, e.g. segregation.k=0.5 or output.times=[0,100])";

segrheo::LoadedCase load(const std::string& path, const segrheo::CaseOverrides& overrides) {
  segrheo::LoadedCase loaded = segrheo::load_case_file(path, overrides);
  for (const auto& w : loaded.warnings) std::cerr << "warning: " << w << "\n";
  return loaded;
}

std::string duration_text(double seconds) {
  const long s = std::lround(seconds);
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60) out << (s % 3600) / 60 << "m";
  out << s % 60 << "s";
  return out.str();
}

struct CalibrateArgs {
  std::string path, out_dir;
  bool resume = false, restart = false;
  int threads = 0, stop_after = 0, cycles = 0;
  std::vector<std::string> set;
};

int calibrate(const CalibrateArgs& args) {
  const auto overrides = overrides_of(args.set);
  // The run records the case as run: the file's text, or with --set the values it was run with.
  const std::string file_text = segrheo::read_case_file(args.path);
  segrheo::DemCase c = segrheo::load_dem_case_text(file_text, args.path, overrides);
  const std::string text = segrheo::case_text_with_overrides(file_text, overrides, args.path);
  if (args.threads > 0) c.scene.simulation.threads = args.threads;
  if (args.cycles > 0 && c.kind == segrheo::DemScene::rheology) {
    // --cycles takes the first N inclines of the case (steepest first); mu(I) needs three.
    auto& inclines = c.rheology.inclines_degrees;
    if (args.cycles < 3 || args.cycles > static_cast<int>(inclines.size())) {
      throw CLI::ValidationError("--cycles", "a rheology case takes 3 to " +
                                                 std::to_string(inclines.size()) +
                                                 " inclines (its rheology.inclinations_deg)");
    }
    inclines.resize(static_cast<std::size_t>(args.cycles));
  }
  if (args.cycles > 0) c.cycles = args.cycles;
  segrheo::CalibrationRunOptions options;
  if (!args.out_dir.empty()) options.output_directory = args.out_dir;
  options.resume = args.resume;
  options.restart = args.restart;
  options.stop_after_cycles = args.stop_after;
  // Progress on stderr at most every 5 s of wall time.
  auto last = std::chrono::steady_clock::now();
  options.progress = [&](const segrheo::CalibrationProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(5)) return;
    last = now;
    std::cerr << "progress: cycle " << p.cycle + 1 << "/" << p.cycles << " " << p.phase
              << ", t = " << std::fixed << std::setprecision(1) << p.time << std::defaultfloat
              << ", " << std::setprecision(3) << p.particle_steps_per_second
              << " particle-steps/s, wall " << duration_text(p.wall_seconds) << ", ETA "
              << duration_text(p.eta_seconds) << "\n";
  };
  const auto report = segrheo::run_calibration(c, text, options);
  if (!report.complete) {
    std::cout << "segrheo calibrate " << args.path << ": paused after " << report.finished_cycles
              << " of " << c.cycles << " cycles (wall " << duration_text(report.wall_seconds)
              << "); continue with --resume\n";
    return kOk;
  }
  if (!report.windows.empty()) {
    const auto centres = segrheo::dem::species_centres(report.windows.back().profile);
    std::cout << "segrheo calibrate " << args.path << "\n"
              << "  mixture windows " << report.finished_cycles << " (" << report.resumed_cycles
              << " resumed), grains " << report.grains << ", wall "
              << duration_text(report.wall_seconds) << "\n"
              << "  last window: centre of mass of the large grains " << centres.large
              << ", of the small " << centres.small << " (d_S above the base)\n"
              << "  output: " << report.output_directory << "/profile.csv\n";
    return kOk;
  }
  if (report.rheology) {
    const auto& r = *report.rheology;
    std::cout << "segrheo calibrate " << args.path << "\n"
              << "  inclines " << report.finished_cycles << " (" << report.resumed_cycles
              << " resumed), " << report.rheology_points.size() << " bulk bins, grains "
              << report.grains << ", wall " << duration_text(report.wall_seconds) << "\n"
              << "  mu_s = " << r.mu_s << " +- " << r.mu_s_error << ", mu_2 = " << r.mu_2 << " +- "
              << r.mu_2_error << ", I_0 = " << r.inertial_scale << " +- " << r.inertial_scale_error
              << "\n"
              << (r.friction_determined
                      ? ""
                      : "  warning: mu(I) is not determined by these inclines; calibration.yaml "
                        "does not provide it\n")
              << "  phi_max = " << r.phi_max << " +- " << r.phi_max_error
              << ", phi_slope = " << r.phi_slope << " +- " << r.phi_slope_error << "\n"
              << "  output: " << report.output_directory << "/calibration.yaml\n";
    return kOk;
  }
  const auto& f = report.calibration.fit;
  std::cout << "segrheo calibrate " << args.path << "\n"
            << "  cycles " << report.calibration.cycles << " (" << report.resumed_cycles
            << " resumed), trajectories " << report.calibration.trajectories << ", grains "
            << report.grains << ", wall " << duration_text(report.wall_seconds) << "\n"
            << "  m_N = " << f.neutral_mass << "  [" << f.neutral_mass_low << ", "
            << f.neutral_mass_high << "] (95%)\n"
            << "  c   = " << f.drag << "  [" << f.drag_low << ", " << f.drag_high << "] (95%)\n"
            << "  phi = " << report.calibration.phi
            << ", I = " << report.calibration.inertial_number << ", b = " << report.calibration.b
            << " at y = " << report.calibration.tether_height << "\n"
            << "  output: " << report.output_directory << "/calibration.yaml\n";
  if (std::abs(report.calibration.kinetic_energy_drift) > 0.05) {
    std::cerr << "warning: the kinetic energy per grain changed by "
              << 100.0 * report.calibration.kinetic_energy_drift
              << "% from the first cycle to the last: the flow was not steady (a longer "
                 "protocol.start_hold_time, or a larger protocol.ke_window)\n";
  }
  return kOk;
}

// Options shared by compare and fit.
struct StudyArgs {
  std::string case_path, out_dir, height_from = "case", free, on = "f_L";
  std::vector<std::string> references;  // several: independent runs of one scene, combined
  std::optional<double> y_min, y_max, steady_from;
  double block_time = 100.0;
  bool raw_block_errors = false;
  bool no_plot = false;
  std::vector<std::string> vary, set;
  int band_samples = 200;
};

std::string joined(const std::vector<std::string>& paths) {
  std::string s;
  for (const auto& p : paths) s += (s.empty() ? "" : " ") + p;
  return s;
}

void add_study_options(CLI::App* cmd, StudyArgs& a) {
  cmd->add_option("reference", a.references,
                  "DEM mixture run directory, or CSV with columns y, f_L [, u, phi, f_L_se, "
                  "u_se, phi_se; three or more species: f_<name>, f_<name>_se]; several: "
                  "independent runs of one scene, taken together as "
                  "their mean with errors from their scatter")
      ->required();
  cmd->add_option("--out", a.out_dir, "output directory");
  cmd->add_option("--y-min", a.y_min, "lowest reference bin to use, d_S above the base (0)");
  cmd->add_option("--y-max", a.y_max, "highest reference bin to use, d_S (the layer height)");
  cmd->add_option("--height-from", a.height_from,
                  "layer height of the prediction: the case's flow.height, or the reference's "
                  "surface (where phi falls to half its bulk value)")
      ->check(CLI::IsMember({"case", "reference"}));
  cmd->add_option("--steady-from", a.steady_from,
                  "DEM run: average the windows from this time on (default: where the plateau "
                  "fit of the species' separation has made 98% of its approach)");
  cmd->add_option("--block-time", a.block_time,
                  "DEM run: length of the blocks the standard errors are taken over (100)")
      ->check(positive());
  cmd->add_flag("--raw-block-errors", a.raw_block_errors,
                "DEM run: the errors over blocks as they are, without the correction for a flow "
                "that fluctuates more slowly than a block (docs/theory.md, SA4)");
  cmd->add_flag("--no-plot", a.no_plot, "do not call gnuplot");
  cmd->add_option("--vary", a.vary,
                  "KEY=LOW:HIGH, a parameter's 95% interval (repeatable): draws the prediction's "
                  "uncertainty band (e.g. segregation.neutral_mass=3.75:5.15)");
  cmd->add_option("--set", a.set, kSetHelp);
  cmd->add_option("--band-samples", a.band_samples, "solves for the band (200)")
      ->check(CLI::Range(20, 100000));
}

std::string default_out(const std::string& case_dir, const char* suffix) {
  std::string d = case_dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d + suffix;
}

segrheo::LoadedReference study_reference(const StudyArgs& a) {
  segrheo::SteadyAverageOptions steady;
  steady.block_time = a.block_time;
  steady.correct_for_correlation = !a.raw_block_errors;
  steady.steady_from = a.steady_from;
  auto ref = segrheo::load_references(a.references, steady);
  if (!ref.shown_steady) {
    std::cerr << "warning: " << ref.profile.source
              << ": the DEM run is not shown steady (comparison.yaml: steady_shown)\n";
  }
  return ref;
}

segrheo::CompareOptions compare_options(const StudyArgs& a) {
  segrheo::CompareOptions o;
  o.range.y_min = a.y_min;
  o.range.y_max = a.y_max;
  o.height_from_reference = a.height_from == "reference";
  for (const auto& v : a.vary) {
    try {
      o.band.vary.push_back(segrheo::parse_varied_parameter(v));
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--vary", e.what());
    }
  }
  o.band.samples = a.band_samples;
  return o;
}

void print_comparison(const segrheo::ProfileComparison& c, const segrheo::LoadedReference& ref,
                      const std::string& height_from) {
  std::cout << "  layer height h = " << c.height << " d_S (from the " << height_from << ")";
  if (ref.profile.surface_height) {
    std::cout << "; reference surface " << *ref.profile.surface_height << " d_S";
  }
  std::cout << "\n  " << c.bins.size() << " reference bins in [" << c.y_min << ", " << c.y_max
            << "] d_S (" << c.skipped << " outside)\n"
            << "  f_L: rms " << c.f_L.rms << ", max |diff| " << c.f_L.max_abs;
  if (c.f_in_band_share) std::cout << ", in band " << 100.0 * *c.f_in_band_share << "%";
  if (c.f_L.chi2_per_point) std::cout << ", chi2/point " << *c.f_L.chi2_per_point;
  std::cout << "; rms above y = 1: " << c.f_L_above_base.rms << "\n";
  if (c.u) {
    std::cout << "  u:   rms " << c.u->rms << ", max |diff| " << c.u->max_abs;
    if (c.u_in_band_share) std::cout << ", in band " << 100.0 * *c.u_in_band_share << "%";
    if (c.u->chi2_per_point) std::cout << ", chi2/point " << *c.u->chi2_per_point;
    std::cout << "\n";
  }
  for (const auto& sp : c.species) {
    const segrheo::SeriesStats& s = sp.stats;
    std::cout << "  f_" << sp.name << ": rms " << s.rms << ", max |diff| " << s.max_abs;
    if (s.chi2_per_point) std::cout << ", chi2/point " << *s.chi2_per_point;
    std::cout << "\n";
  }
  if (!c.unmatched_species.empty()) {
    std::cout << "  species named by one side only (not compared):";
    for (const auto& n : c.unmatched_species) std::cout << " " << n;
    std::cout << "\n";
  }
  if (c.separation_rms) {
    std::cout << "  separation y_L - y_S: rms " << *c.separation_rms << " d_S over " << c.t.size()
              << " times\n";
    if (c.separation_fit_ref && c.separation_fit_pred &&
        !(c.separation_fit_ref->determined && c.separation_fit_pred->determined)) {
      std::cout << "  approach to the plateau (SA1): not determined by "
                << (c.separation_fit_ref->determined ? "the prediction" : "the reference") << "\n";
    } else if (c.separation_fit_ref && c.separation_fit_pred) {
      std::cout << "  approach to the plateau (SA1): T = " << c.separation_fit_pred->time_constant
                << " (prediction) against " << c.separation_fit_ref->time_constant
                << " (reference), ratio "
                << c.separation_fit_pred->time_constant / c.separation_fit_ref->time_constant
                << "; plateau " << c.separation_fit_pred->s_inf << " against "
                << c.separation_fit_ref->s_inf << " d_S\n";
    }
    for (const auto& p : c.pair_separations) {
      std::cout << "  separation " << p.upper << " - " << p.lower << ": rms " << p.rms << " d_S";
      if (p.time_constants_comparable())
        std::cout << "; T = " << p.fit_pred->time_constant << " (prediction) against "
                  << p.fit_ref->time_constant << " (reference), plateau " << p.fit_pred->s_inf
                  << " against " << p.fit_ref->s_inf << " d_S";
      else if (p.overshoots)
        std::cout << "; the reference overshoots (rises and falls back): no time constants "
                     "compared";
      std::cout << "\n";
    }
  }
}

// Two DEM runs of one scene (or a DEM run and a reference CSV) against each other.
int compare_references(const StudyArgs& a, const segrheo::LoadedReference& ref) {
  if (!a.set.empty() || !a.vary.empty() || a.height_from != "case")
    throw CLI::ValidationError("--set/--vary/--height-from",
                               "apply to a case; " + a.case_path + " is a DEM run, compared with " +
                                   joined(a.references) + " as it is");
  StudyArgs first = a;
  first.references = {a.case_path};
  const auto other = study_reference(first);
  segrheo::ComparisonOptions range;
  range.y_min = a.y_min;
  range.y_max = a.y_max;
  const auto agreement = segrheo::compare_references(other.profile, ref.profile, range);
  std::vector<std::pair<std::string, std::string>> context;
  for (const auto& [tag, r] : {std::pair{"a_", &other}, std::pair{"b_", &ref}})
    for (const auto& [key, value] : r->steadiness) context.emplace_back(tag + key, value);
  const std::string out = a.out_dir.empty() ? default_out(a.case_path, "_compare") : a.out_dir;
  const auto notices =
      segrheo::write_agreement(out, agreement, other.profile, ref.profile, context, !a.no_plot);
  std::cout << "segrheo compare " << a.case_path << " " << joined(a.references)
            << " (two references: b - a)\n  " << agreement.bins.size() << " common bins in ["
            << agreement.y_min << ", " << agreement.y_max << "] d_S\n";
  auto print = [](const char* name, const segrheo::AgreementStats& s) {
    std::cout << "  " << name << ": rms " << s.rms << ", max |diff| " << s.max_abs;
    if (s.chi2_per_point) std::cout << ", chi2/point " << *s.chi2_per_point;
    if (s.within_95) std::cout << ", within 95%: " << 100.0 * *s.within_95 << "% of bins";
    std::cout << "\n";
  };
  print("f_L", agreement.f_L);
  if (agreement.u) print("u", *agreement.u);
  if (agreement.phi) print("phi", *agreement.phi);
  for (const auto& [name, s] : agreement.species) print(("f_" + name).c_str(), s);
  for (const auto& n : other.notes) std::cout << "note (a): " << n << "\n";
  for (const auto& n : ref.notes) std::cout << "note (b): " << n << "\n";
  for (const auto& n : agreement.notes) std::cout << "note: " << n << "\n";
  for (const auto& n : notices) std::cout << "notice: " << n << "\n";
  std::cout << "  output: " << out << "/agreement.yaml\n";
  return kOk;
}

int compare(const StudyArgs& a) {
  const auto ref = study_reference(a);
  if (segrheo::is_dem_run_directory(a.case_path)) return compare_references(a, ref);
  const auto options = compare_options(a);
  const bool run_dir = std::filesystem::is_directory(a.case_path);
  segrheo::CaseComparison c;
  std::string out = a.out_dir;
  if (run_dir) {
    if (!a.set.empty())
      throw CLI::ValidationError(
          "--set", "applies to a case file; " + a.case_path + " is the output of a finished run");
    c = segrheo::compare_run_directory(a.case_path, ref, options);
    if (out.empty()) out = default_out(a.case_path, "_compare");
  } else {
    const auto loaded = load(a.case_path, overrides_of(a.set));
    c = segrheo::compare_case(loaded.value, ref, options);
    if (out.empty()) out = default_out(loaded.value.output.directory, "_compare");
  }
  const auto notices = segrheo::write_comparison(out, c, ref.profile, !a.no_plot);
  std::cout << "segrheo compare " << a.case_path << " " << joined(a.references) << "\n";
  print_comparison(c.comparison, ref, a.height_from);
  for (const auto& n : c.context.notes) std::cout << "note: " << n << "\n";
  for (const auto& n : notices) std::cout << "notice: " << n << "\n";
  std::cout << "  output: " << out << "/comparison.yaml\n";
  return kOk;
}

int fit(const StudyArgs& a) {
  const auto ref = study_reference(a);
  const auto loaded = load(a.case_path, overrides_of(a.set));
  segrheo::FitOptions f;
  std::stringstream keys(a.free);
  for (std::string k; std::getline(keys, k, ',');) {
    if (k.empty()) continue;
    try {
      (void)segrheo::case_parameter(loaded.value, k);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--free", e.what());
    }
    f.free.push_back(k);
  }
  if (f.free.empty()) throw CLI::ValidationError("--free", "name at least one case key");
  f.on_u = a.on == "f_L,u";
  const auto options = compare_options(a);
  f.range = options.range;
  segrheo::Case start = loaded.value;
  if (options.height_from_reference) {
    // The height is taken once, as compare takes it; the fit then moves the free keys only.
    start = segrheo::compare_case(start, ref, options).solved;
  }
  segrheo::check_same_scene(start, ref.profile);
  const auto result = segrheo::fit_case(start, ref.profile, f);
  auto fitted =
      segrheo::compare_case(result.fitted, ref, segrheo::CompareOptions{f.range, false, {}});
  fitted.context.height_from = options.height_from_reference ? "reference's surface" : "case";
  const std::string out =
      a.out_dir.empty() ? default_out(loaded.value.output.directory, "_fit") : a.out_dir;
  const auto notices = segrheo::write_fit(out, result, fitted, ref.profile, !a.no_plot);
  std::cout << "segrheo fit " << a.case_path << " " << joined(a.references) << "\n";
  for (const auto& p : result.parameters) {
    std::cout << "  " << p.key << " = " << p.value << "  [" << p.ci_low << ", " << p.ci_high
              << "] (95%), from " << p.start << "\n";
  }
  if (result.A) {
    std::cout << "  A = " << *result.A;
    if (result.A_low) std::cout << "  [" << *result.A_low << ", " << *result.A_high << "] (95%)";
    std::cout << "\n";
  }
  std::cout << "  f_L rms " << result.before.f_L.rms << " -> " << result.after.f_L.rms << " over "
            << result.points << " bins" << (result.converged ? "" : " (not converged)") << "\n";
  for (const auto& n : result.notes) std::cout << "note: " << n << "\n";
  for (const auto& n : notices) std::cout << "notice: " << n << "\n";
  std::cout << "  output: " << out << "/fit.yaml, " << out << "/fitted_case.yaml\n";
  return kOk;
}

struct SweepArgs {
  std::string case_path, out_dir, collect, emit, plot;
  std::vector<std::string> over, set, references;
  std::optional<double> y_min, y_max;
  bool zip = false, restart = false, no_plot = false;
  int jobs = 1;
};

void print_sweep(const std::string& what, const segrheo::SweepReport& r) {
  const std::size_t n = r.points.size();
  std::cout << "segrheo sweep " << what << ": " << n << " points, " << r.ok << " ok";
  if (r.invalid > 0) std::cout << ", " << r.invalid << " invalid";
  if (r.failed > 0) std::cout << ", " << r.failed << " failed";
  if (r.ok + r.invalid + r.failed < n)
    std::cout << ", " << n - r.ok - r.invalid - r.failed << " missing";
  if (r.resumed > 0) std::cout << " (" << r.resumed << " from the interrupted run)";
  std::cout << "; wall " << segrheo::fmt_g(r.wall_seconds, 3) << " s\n";
  std::vector<std::string> said;
  for (const auto& p : r.points)
    for (const auto& w : p.warnings)
      if (std::find(said.begin(), said.end(), w) == said.end()) said.push_back(w);
  for (const auto& w : said) std::cerr << "warning: " << w << "\n";
  int listed = 0;
  for (const auto& p : r.points) {
    if (p.status == "ok") continue;
    if (++listed > 10) {
      std::cout << "  ... (every point's status and error: sweep.csv)\n";
      break;
    }
    std::string settings;
    for (const auto& o : p.point.settings) {
      if (!settings.empty()) settings += ' ';
      settings += o.text();
    }
    std::cout << "  " << p.point.name << " (" << settings << "): " << p.status << ": "
              << p.error.substr(0, p.error.find('\n')) << "\n";
  }
  for (const auto& notice : r.notices) std::cout << "notice: " << notice << "\n";
  std::cout << "  output: " << r.directory << "/sweep.csv\n";
}

int sweep(const SweepArgs& a) {
  std::optional<segrheo::LoadedReference> ref;
  if (!a.references.empty()) {
    ref = segrheo::load_references(a.references);
    if (!ref->shown_steady)
      std::cerr << "warning: " << joined(a.references) << ": not every DEM run is shown steady\n";
  }
  segrheo::SweepOptions o;
  o.jobs = a.jobs;
  o.restart = a.restart;
  o.plot = !a.no_plot;
  std::stringstream quantities(a.plot);
  for (std::string q; std::getline(quantities, q, ',');)
    if (!q.empty()) o.plot_quantities.push_back(q);
  o.reference = ref ? &*ref : nullptr;
  o.range.y_min = a.y_min;
  o.range.y_max = a.y_max;
  auto last = std::chrono::steady_clock::now();
  o.progress = [&](const segrheo::SweepProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(2) && p.done < p.total) return;
    last = now;
    std::cerr << "progress: " << p.done << " of " << p.total << " points (" << p.point << " "
              << p.status << "), wall " << duration_text(p.wall_seconds) << "\n";
  };
  if (!a.collect.empty()) {
    if (!a.case_path.empty() || !a.over.empty() || !a.emit.empty())
      throw CLI::ValidationError("--collect", "takes only the directory of an emitted sweep");
    const auto report = segrheo::collect_sweep(a.collect, o);
    print_sweep("--collect " + a.collect, report);
    return report.ok == report.points.size() ? kOk : kSolver;
  }
  if (a.case_path.empty())
    throw CLI::ValidationError("case", "name the case file to sweep (or --collect DIR)");
  if (segrheo::is_dem_case_text(segrheo::read_case_file(a.case_path)))
    throw segrheo::ConfigError({{a.case_path, "dem", 0,
                                 "this is a DEM case: a sweep runs continuum cases (vary a DEM "
                                 "case with `segrheo calibrate --set`)"}});
  const auto settings = overrides_of(a.set);
  const auto loaded = load(a.case_path, settings);
  segrheo::SweepPlan plan;
  plan.zip = a.zip;
  try {
    for (const auto& over : a.over) plan.axes.push_back(segrheo::parse_sweep_axis(over));
    (void)segrheo::sweep_points(plan);
  } catch (const std::invalid_argument& e) {
    // No --over: the case file's sweep: section.
    if (!a.over.empty() || !loaded.value.sweep)
      throw CLI::ValidationError(
          "--over", std::string(e.what()) + " (or give the case file a sweep: section)");
    plan = *loaded.value.sweep;
    if (a.zip) plan.zip = true;
  }
  if (!a.over.empty() && loaded.value.sweep)
    std::cerr << "notice: --over replaces the sweep: section of " << a.case_path << "\n";
  if (!a.emit.empty()) {
    const auto n = segrheo::emit_sweep(a.case_path, plan, settings, a.emit);
    std::cout << "segrheo sweep " << a.case_path << ": " << n << " points written to " << a.emit
              << "/cases\n  run them:  cd " << a.emit
              << " && sbatch job_array.sh   (Slurm; the script says how to run them without)\n"
              << "  then:      segrheo sweep --collect " << a.emit << "\n";
    return kOk;
  }
  o.directory =
      a.out_dir.empty() ? default_out(loaded.value.output.directory, "_sweep") : a.out_dir;
  o.settings = settings;
  const auto report = segrheo::run_sweep(a.case_path, plan, o);
  print_sweep(a.case_path, report);
  return report.ok == report.points.size() ? kOk : kSolver;
}

// segrheo help [TOPIC]: the sections of docs/case-format.md, and the list of case keys.
int help(const std::string& topic) {
  const auto& topics = help_topics();
  if (topic.empty()) {
    std::cout << "segrheo help TOPIC: the case format (docs/case-format.md), by topic\n";
    for (const auto& t : topics)
      std::cout << "  " << std::left << std::setw(13) << t.name << t.heading << "\n";
    std::cout << "  " << std::left << std::setw(13) << "keys"
              << "every dotted key of a case file (for --set, --over, --free)\n";
    return kOk;
  }
  if (topic == "keys") {
    for (const auto& k : case_keys()) std::cout << k << "\n";
    return kOk;
  }
  std::vector<std::string> names{"keys"};
  for (const auto& t : topics) {
    if (topic == t.name) {
      std::cout << t.text;
      return kOk;
    }
    names.emplace_back(t.name);
  }
  const std::string near = segrheo::nearest_key(topic, names);
  std::string all;
  for (const auto& n : names) {
    if (!all.empty()) all += ", ";
    all += n;
  }
  throw CLI::ValidationError("help", "no topic '" + topic + "'" +
                                         (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                         "; topics: " + all);
}

}  // namespace

namespace {

int run_cli(int argc, char** argv) {
  CLI::App app{
      "segrheo: size segregation and rheology of granular chute flows "
      "(force-based theory of Tripathi et al., PRE 103, L031301, 2021)"};
  app.set_version_flag("--version", segrheo::provenance());
  app.require_subcommand(1);

  std::string check_path;
  std::vector<std::string> check_set;
  auto* check = app.add_subcommand("check", "Validate a case file and report every problem");
  check->add_option("case", check_path, "case file (YAML)")->required();
  check->add_option("--set", check_set, kSetHelp);

  std::string run_path;
  std::string out_dir;
  std::vector<std::string> run_set;
  bool no_plot = false;
  auto* run = app.add_subcommand("run", "Run a case and write its output directory");
  run->add_option("case", run_path, "case file (YAML)")->required();
  run->add_option("--set", run_set, kSetHelp);
  run->add_option("--out", out_dir, "output directory (overrides output.directory)");
  run->add_flag("--no-plot", no_plot, "do not call gnuplot");
  bool force = false;
  run->add_flag("--force", force,
                "run a case estimated to need more than 500 MB or 5 min (refused without it)");

  CalibrateArgs cal;
  auto* calibrate_cmd = app.add_subcommand(
      "calibrate",
      "Run a DEM case: the intruder protocol or a rheology sweep (writes calibration.yaml), or a "
      "mixture (writes its profiles)");
  calibrate_cmd->add_option("case", cal.path, "DEM case file (YAML with a dem: section)")
      ->required();
  calibrate_cmd->add_option("--out", cal.out_dir, "output directory (overrides output.directory)");
  calibrate_cmd->add_option("--set", cal.set, kSetHelp);
  auto* resume = calibrate_cmd->add_flag("--resume", cal.resume,
                                         "continue the interrupted run in <out>.incomplete");
  calibrate_cmd->add_flag("--restart", cal.restart, "discard an interrupted run and start again")
      ->excludes(resume);
  calibrate_cmd->add_option("--threads", cal.threads, "OpenMP threads (overrides dem.threads)")
      ->check(at_least_one());
  calibrate_cmd
      ->add_option("--cycles", cal.cycles,
                   "cycles in all (overrides protocol.cycles; also when resuming, to end a run "
                   "sooner or later than its case file says)")
      ->check(at_least_one());
  calibrate_cmd
      ->add_option("--stop-after", cal.stop_after,
                   "pause after this many cycles (continue later with --resume)")
      ->check(at_least_one());

  StudyArgs cmp;
  auto* compare_cmd = app.add_subcommand(
      "compare", "Measure a prediction against reference data (DEM mixture run or CSV)");
  compare_cmd
      ->add_option("case", cmp.case_path,
                   "case file, the output directory of a run, or a second DEM mixture "
                   "run (the two references are then compared with each other)")
      ->required();
  add_study_options(compare_cmd, cmp);

  StudyArgs fit_args;
  auto* fit_cmd = app.add_subcommand(
      "fit", "Fit case parameters to reference data by least squares, with 95% intervals");
  fit_cmd->add_option("case", fit_args.case_path, "case file")->required();
  add_study_options(fit_cmd, fit_args);
  fit_cmd
      ->add_option("--free", fit_args.free,
                   "the case keys to fit, comma-separated (e.g. segregation.k,diffusion.b)")
      ->required();
  fit_cmd->add_option("--on", fit_args.on, "what to fit: f_L, or f_L and u (f_L,u)")
      ->check(CLI::IsMember({"f_L", "f_L,u"}));

  SweepArgs sw;
  auto* sweep_cmd = app.add_subcommand(
      "sweep",
      "Run a case over a grid of values (--over KEY=V1,V2,...), each point into its own "
      "directory, and tabulate every point's summary in sweep.csv");
  sweep_cmd->add_option("case", sw.case_path, "case file (YAML)");
  sweep_cmd->add_option("--over", sw.over,
                        "KEY=V1,V2,... or KEY=LOW:HIGH:N (N evenly spaced values): a swept key "
                        "(repeatable; every combination, or with --zip the lists side by side)");
  sweep_cmd->add_flag("--zip", sw.zip, "the i-th values of every --over together");
  sweep_cmd->add_option("--jobs", sw.jobs, "points run at once (threads; 1)")
      ->check(at_least_one());
  sweep_cmd->add_option("--out", sw.out_dir, "output directory (default: output.directory_sweep)");
  sweep_cmd->add_option("--set", sw.set, kSetHelp);
  sweep_cmd
      ->add_option("--reference", sw.references,
                   "DEM mixture run or CSV: each point's rms against it (f_L_rms, u_rms); given "
                   "again for independent runs of one scene, their ensemble (as for compare)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep_cmd->add_option("--y-min", sw.y_min, "with --reference: lowest bin to use, d_S (0)");
  sweep_cmd->add_option("--y-max", sw.y_max, "with --reference: highest bin to use, d_S");
  sweep_cmd->add_option("--plot", sw.plot,
                        "summary quantities to plot against the first swept key, comma-separated "
                        "(f_0L,large_centre_of_mass,surface_velocity,f_L_rms)");
  sweep_cmd->add_flag("--no-plot", sw.no_plot, "do not call gnuplot");
  sweep_cmd->add_flag("--restart", sw.restart,
                      "discard an interrupted sweep of another plan in <out>.incomplete");
  sweep_cmd->add_option("--emit", sw.emit,
                        "write the points as case files and a Slurm job-array script into this "
                        "directory instead of running them");
  sweep_cmd->add_option("--collect", sw.collect,
                        "gather the results of an emitted sweep's directory into its sweep.csv");

  std::string help_topic;
  auto* help_cmd = app.add_subcommand(
      "help", "The case format by topic (docs/case-format.md); `segrheo help` lists the topics");
  help_cmd->add_option("topic", help_topic, "case, set, sweep, calibration, dem, or keys");

  std::string export_path, export_dir;
  auto* dem_cmd =
      app.add_subcommand("dem", "DEM tools: export a DEM case to LAMMPS, analyse its run");
  dem_cmd->require_subcommand(1);
  auto* export_cmd = dem_cmd->add_subcommand(
      "export-lammps", "Write the scene, contact law and protocol of a DEM case as a LAMMPS input");
  export_cmd->add_option("case", export_path, "DEM case file (YAML with a dem: section)")
      ->required();
  export_cmd->add_option("--out", export_dir, "directory for in.segrheo and its data files")
      ->required();
  std::string analyse_path, analyse_run, analyse_out;
  auto* analyse_cmd = dem_cmd->add_subcommand(
      "analyse-lammps",
      "Analyse a finished LAMMPS run of an exported DEM case as `calibrate` analyses its own");
  analyse_cmd->add_option("case", analyse_path, "the DEM case file it was exported from")
      ->required();
  analyse_cmd->add_option("run", analyse_run, "the directory lmp ran in.segrheo in")->required();
  analyse_cmd->add_option("--out", analyse_out,
                          "output directory for calibration.yaml and the CSV files (default: "
                          "RUN/calibration)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsage;
  }

  try {
    // An empty --out would silently mean "the case's directory".
    const std::pair<CLI::App*, const std::string*> outs[] = {{run, &out_dir},
                                                             {calibrate_cmd, &cal.out_dir},
                                                             {compare_cmd, &cmp.out_dir},
                                                             {fit_cmd, &fit_args.out_dir},
                                                             {sweep_cmd, &sw.out_dir},
                                                             {export_cmd, &export_dir},
                                                             {analyse_cmd, &analyse_out}};
    for (const auto& [cmd, given] : outs) {
      if (*cmd && cmd->count("--out") > 0 && given->empty()) {
        throw CLI::ValidationError("--out", "must name a directory (it is empty)");
      }
    }
    if (*calibrate_cmd) return calibrate(cal);
    if (*compare_cmd) return compare(cmp);
    if (*fit_cmd) return fit(fit_args);
    if (*sweep_cmd) return sweep(sw);
    if (*help_cmd) return help(help_topic);
    if (*export_cmd) {
      const auto c = segrheo::load_dem_case_file(export_path);
      const auto e = segrheo::export_lammps_case(c, export_dir);
      std::cout << "segrheo dem export-lammps " << export_path << ": " << e.grains
                << " grains\n  input: " << e.input << "\n  run:   cd " << export_dir
                << " && mpirun -np 4 lmp -in in.segrheo   (Debian: apt-get install lammps)\n";
      return kOk;
    }
    if (*analyse_cmd) {
      const auto c = segrheo::load_dem_case_file(analyse_path);
      const std::string out = analyse_out.empty() ? analyse_run + "/calibration" : analyse_out;
      const auto r = segrheo::analyse_lammps_run(c, analyse_run, out);
      if (c.kind == segrheo::DemScene::mixture) {
        const auto centres = segrheo::dem::species_centres(r.windows.back().profile);
        std::cout << "segrheo dem analyse-lammps " << analyse_path << " " << analyse_run << ": "
                  << r.windows.size() << " of " << c.cycles << " mixture windows (" << r.analysed
                  << " from their dumps now), " << r.grains
                  << " grains\n  last window: centre of mass of the large grains " << centres.large
                  << ", of the small " << centres.small
                  << " (d_S above the base)\n  output: " << r.output_directory << "/"
                  << (r.complete ? ""
                                 : " (unfinished: the next analysis of this run goes on there)")
                  << "\n";
        return kOk;
      }
      const auto& f = r.calibration.fit;
      std::cout << "segrheo dem analyse-lammps " << analyse_path << " " << analyse_run << ": "
                << r.calibration.cycles << " cycles, " << r.calibration.trajectories
                << " trajectories\n  m_N = " << f.neutral_mass << ", c = " << f.drag
                << ", phi = " << r.calibration.phi << ", I = " << r.calibration.inertial_number
                << " at the tether height\n  output: " << r.output_directory << "/\n";
      return kOk;
    }
    if (*check && segrheo::is_dem_case_text(segrheo::read_case_file(check_path))) {
      const auto c = segrheo::load_dem_case_file(check_path, overrides_of(check_set));
      if (c.kind == segrheo::DemScene::mixture) {
        std::cout << check_path << ": ok (DEM mixture case: r = " << c.scene.size_ratio
                  << ", f_T = " << c.scene.large_fraction << ", " << c.cycles << " windows)\n";
      } else if (c.kind == segrheo::DemScene::rheology) {
        std::cout << check_path << ": ok (DEM calibration case: rheology at " << c.cycles
                  << " inclines)\n";
      } else {
        std::cout << check_path << ": ok (DEM calibration case: " << c.scene.intruder_heights.size()
                  << " intruders of r = " << c.scene.intruder_ratio << ", " << c.cycles
                  << " cycles)\n";
      }
      return kOk;
    }
    if (*check) {
      const auto settings = overrides_of(check_set);
      const auto loaded = load(check_path, settings);
      segrheo::check_inputs(loaded.value);
      const auto estimate = segrheo::estimate_run(loaded.value);
      std::cout << check_path << ": ok (" << loaded.value.solver.method << ", "
                << loaded.value.segregation.model << " segregation"
                << (estimate.worth_saying() ? "; the run takes " + estimate.text() : "") << ")\n";
      if (loaded.value.sweep) {
        // Every point of the file's sweep, read as `segrheo sweep` will read it.
        const auto refused =
            segrheo::refused_sweep_points(check_path, *loaded.value.sweep, settings);
        const auto n = segrheo::sweep_points(*loaded.value.sweep).size();
        std::cout << "  sweep: " << n << " points, " << n - refused.size() << " valid\n";
        for (const auto& r : refused) std::cerr << "error: " << r << "\n";
        if (!refused.empty()) return kBadCase;
      }
      return kOk;
    }
    if (segrheo::is_dem_case_text(segrheo::read_case_file(run_path))) {
      throw segrheo::ConfigError({{run_path, "dem", 0,
                                   "this is a DEM calibration case: run it with `segrheo "
                                   "calibrate " +
                                       run_path + "`"}});
    }
    const auto loaded = load(run_path, overrides_of(run_set));
    if (loaded.value.sweep)
      std::cerr << "notice: " << run_path
                << " has a sweep: section; `segrheo run` runs the case as it is, `segrheo sweep` "
                   "runs its points\n";
    segrheo::RunOptions options;
    if (!out_dir.empty()) options.output_directory = out_dir;
    if (no_plot) options.plot = false;
    // Progress of long transients on stderr, at most every 2 s of wall time: the time reached,
    // the rate the steady test watches, and when it will fall below the tolerance if it keeps
    // decaying as it did since the last line (the approach to steady state is exponential).
    auto last = std::chrono::steady_clock::now();
    const auto started = last;
    struct Seen {
      double t = -1.0, log_rate = 0.0, wall = 0.0;
    } seen;
    options.progress = [&](const segrheo::TransientProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::seconds(2)) return;
      last = now;
      const double wall = std::chrono::duration<double>(now - started).count();
      std::cerr << "progress: t = " << segrheo::fmt_g(p.t, 4)
                << " of t_end = " << segrheo::fmt_g(p.t_end) << ", " << p.steps
                << " steps, max rate " << segrheo::fmt_g(p.rate, 3) << " (steady below "
                << segrheo::fmt_g(p.steady_tolerance) << ")";
      if (seen.t >= 0.0 && p.t > seen.t && p.rate > p.steady_tolerance) {
        const double decay = (seen.log_rate - std::log(p.rate)) / (p.t - seen.t);
        if (decay > 0.0) {
          const double t_more = std::log(p.rate / p.steady_tolerance) / decay;
          std::cerr << ", steady in about " << segrheo::fmt_g(t_more, 3) << " time units ("
                    << duration_text(t_more * (wall - seen.wall) / (p.t - seen.t))
                    << " at this pace)";
        }
      }
      std::cerr << ", wall " << duration_text(wall) << "\n";
      seen = {p.t, std::log(std::max(p.rate, 1e-300)), wall};
    };
    if (const auto estimate = segrheo::estimate_run(loaded.value); estimate.worth_saying()) {
      if (estimate.over_limit() && !force) {
        throw segrheo::ConfigError(
            {{run_path, "solver.cells", 0,
              "this run takes " + estimate.text() +
                  " (estimated), beyond what a run takes "
                  "without --force (" +
                  segrheo::fmt_g(segrheo::RunEstimate::kRunMemoryLimit / 1e6) + " MB or " +
                  segrheo::fmt_g(segrheo::RunEstimate::kRunTimeLimit / 60.0) +
                  " min): pass --force to run it, or take fewer cells"}});
      }
      std::cerr << "notice: this run takes " << estimate.text()
                << " (estimated; progress every 2 s)\n";
    }
    const auto report = segrheo::run_case(loaded.value, options);
    std::cout << "segrheo run " << run_path << " (" << loaded.value.solver.method << ")\n"
              << segrheo::summary_text(report.result, report.run_seconds)
              << "  output: " << report.output_directory << "/\n";
    for (const auto& n : report.notices) std::cout << "notice: " << n << "\n";
    return kOk;
  } catch (const CLI::Error& e) {  // an option that only the case file can judge (--cycles)
    std::cerr << "error: " << e.what() << "\n";
    return kUsage;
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
