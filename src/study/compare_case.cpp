#include "segrheo/study/compare_case.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "segrheo/calibrate/mixture_run_reader.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/gnuplot_plot.hpp"
#include "segrheo/io/reference_reader.hpp"
#include "segrheo/io/staged_output.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/run_ensemble.hpp"

namespace segrheo {
namespace fs = std::filesystem;

LoadedReference load_reference(const std::string& path, const SteadyAverageOptions& steady) {
  LoadedReference out;
  if (!is_dem_run_directory(path)) {
    if (fs::is_directory(path)) {
      throw ConfigError({{path, "", 0,
                          "a directory, but not a DEM run (no case.yaml and cycles/): give a "
                          "DEM mixture run directory or a CSV file with columns y, f_L"}});
    }
    out.profile = read_reference_csv(path);
    return out;
  }
  const MixtureRunRecords run = read_mixture_run(path);
  SteadyAverageOptions options = steady;
  // SA3: the binary mixture's from r, three or more species' from each one's diameter.
  options.size_ratio = run.dem_case.scene.species.empty() ? run.dem_case.scene.size_ratio : 0.0;
  for (const auto& sp : run.dem_case.scene.species) options.diameters.push_back(sp.diameter);
  options.msd_band = run.dem_case.mixture.msd_band;
  const SteadyAverage avg = steady_average(run.windows, run.dem_case.mixture.window_time, options);
  out.profile = avg.profile;
  out.profile.source = path;
  if (!out.profile.species_f.empty()) out.profile.species_names = run.dem_case.species_names;
  out.profile.size_ratio = run.dem_case.scene.size_ratio;
  out.profile.large_fraction = run.dem_case.scene.large_fraction;
  out.profile.density_ratio = run.dem_case.scene.density_ratio;
  out.profile.inclination_deg = run.dem_case.scene.incline_degrees;
  out.profile.species_count =
      run.dem_case.scene.species.empty() ? 2 : run.dem_case.scene.species.size();
  out.notes = avg.notes;
  if (!run.complete) {
    out.notes.push_back("the DEM run is not finished: " + std::to_string(run.windows.size()) +
                        " of " + std::to_string(run.dem_case.cycles) + " windows (" +
                        run.directory + ")");
  }
  out.shown_steady = avg.shown_steady;
  const auto& p = avg.plateau;
  out.steadiness = {
      {"steady_shown", avg.shown_steady ? "true" : "false"},
      {"plateau_fit",
       "{s_inf: " + yaml_number(p.s_inf, 6) + ", s_inf_se: " + yaml_number(p.s_inf_se, 6) +
           ", time_constant: " + yaml_number(p.time_constant, 6) +
           ", time_constant_se: " + yaml_number(p.time_constant_se, 6) +
           ", residual_tau: " + yaml_number(p.residual_tau, 3) +
           ", approach_made: " + yaml_number(p.approach, 4) + ", rms: " + yaml_number(p.rms, 3) +
           "}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)"},
      {"averaged_from", fmt_g(avg.steady_from) + "   # sqrt(d_S/g)"},
      {"averaged_blocks", std::to_string(avg.blocks)},
      {"dem_windows", std::to_string(run.windows.size())}};
  if (!avg.pair_plateaus.empty()) {
    // Three or more species: SA1 of each pair adjacent in size, by name.
    const auto& names = run.dem_case.species_names;
    std::string pairs;
    for (std::size_t k = 0; k < avg.pair_plateaus.size() && k + 1 < names.size(); ++k) {
      const PlateauFit& f = avg.pair_plateaus[k];
      pairs += std::string(k > 0 ? ", " : "") + "{upper: " + yaml_quoted(names[k + 1]) +
               ", lower: " + yaml_quoted(names[k]) + ", s_inf: " + yaml_number(f.s_inf, 5) +
               ", s_inf_se: " + yaml_number(f.s_inf_se, 3) +
               ", time_constant: " + yaml_number(f.time_constant, 5) +
               ", time_constant_se: " + yaml_number(f.time_constant_se, 3) +
               ", approach_made: " + yaml_number(f.approach, 4) +
               ", determined: " + (f.determined ? "true" : "false") + "}";
    }
    out.steadiness.push_back({"pair_plateau_fits", "[" + pairs +
                                                       "]   # (SA1) of each pair adjacent in "
                                                       "size: y_upper - y_lower, d_S"});
  }
  if (avg.correlation) {
    const auto& c = *avg.correlation;
    std::string shares;
    for (std::size_t n = 0; n < c.species.size(); ++n)
      shares += (n ? ", " : "") + fmt_g(c.species[n], 3);
    out.steadiness.push_back(
        {"block_correlation",
         "{long_block_time: " + fmt_g(c.long_block_time) +
             ", long_blocks: " + std::to_string(c.long_blocks) + ", g_f_L: " + fmt_g(c.f_L, 3) +
             ", g_u: " + fmt_g(c.u, 3) + ", g_phi: " + fmt_g(c.phi, 3) +
             (shares.empty() ? "" : ", g_species: [" + shares + "]") +
             ", applied: " + (c.applied ? "true" : "false") +
             "}   # (SA4): the squared errors of the long blocks over those of the blocks, summed "
             "over the bins; applied: the errors were multiplied by sqrt(max(1, g))"});
  }
  if (avg.diffusivity) {
    const auto& d = *avg.diffusivity;
    const auto me = [](const MeanAndError& m) {
      return "[" + fmt_g(m.mean, 4) + ", " + fmt_g(m.se, 2) + "]";
    };
    // Three or more species: b of each by name. The smallest named small and the largest named
    // large are b_small and b_large already; another species that takes one of the fixed names
    // (small, large, mix) gets b_<name>_species, so that each key appears once.
    std::string each;
    const auto& names = run.dem_case.species_names;
    const std::size_t count = std::min(d.b_species.size(), names.size());
    for (std::size_t n = 0; n < count; ++n) {
      const std::string& name = names[n];
      if ((name == "small" && n == 0) || (name == "large" && n + 1 == d.b_species.size())) continue;
      const bool fixed = name == "small" || name == "large" || name == "mix";
      each += "b_" + name + (fixed ? "_species" : "") + ": " + me(d.b_species[n]) + ", ";
    }
    out.steadiness.push_back(
        {"dem_diffusivity",
         "{b_small: " + me(d.b_small) + ", b_large: " + me(d.b_large) + ", " + each +
             "b_mix: " + me(d.b_mix) + ", shear_rate: " + me(d.shear_rate) +
             ", height: " + me(d.height) + ", windows: " + std::to_string(d.b_small.n) +
             "}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about "
             "mid-height (docs/theory.md, SA3)"});
  }
  return out;
}

LoadedReference load_references(const std::vector<std::string>& paths,
                                const SteadyAverageOptions& steady) {
  if (paths.empty()) throw std::invalid_argument("load_references: no reference");
  if (paths.size() == 1) return load_reference(paths.front(), steady);
  std::vector<ReferenceProfile> runs;
  LoadedReference out;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    LoadedReference r = load_reference(paths[i], steady);
    const std::string tag = "run" + std::to_string(i + 1) + "_";
    out.steadiness.emplace_back(tag + "source", yaml_quoted(paths[i]));
    for (const auto& [key, value] : r.steadiness) out.steadiness.emplace_back(tag + key, value);
    for (const auto& n : r.notes) out.notes.push_back(paths[i] + ": " + n);
    out.shown_steady = out.shown_steady && r.shown_steady;
    runs.push_back(std::move(r.profile));
  }
  RunEnsemble ensemble = combine_runs(runs);
  out.profile = std::move(ensemble.profile);
  // RE2 per quantity: kappa^2 after the floor and the ratio before it.
  const auto kappa2 = [](const std::string& name, const RunScatter& s) {
    if (!s.pooled) return ", " + name + "_kappa2: per_bin";
    return ", " + name + "_kappa2: " + fmt_g(s.kappa2, 4) + ", " + name +
           "_ratio: " + fmt_g(s.ratio, 4);
  };
  std::string scatter = "{runs: " + std::to_string(paths.size()) +
                        ", bins: " + std::to_string(ensemble.f_L.bins) +
                        kappa2("f_L", ensemble.f_L);
  if (out.profile.has_u()) scatter += kappa2("u", ensemble.u);
  if (!out.profile.phi.empty()) scatter += kappa2("phi", ensemble.phi);
  out.steadiness.emplace_back("run_scatter", scatter + "}   # docs/theory.md, RE2");
  for (auto& n : ensemble.notes) out.notes.push_back(std::move(n));
  return out;
}

void check_same_scene(const Case& c, const ReferenceProfile& ref) {
  const auto differs = [](double a, double b, double tol) { return std::abs(a - b) > tol; };
  std::vector<ConfigIssue> issues;
  const std::size_t species = c.mixture.multicomponent() ? c.mixture.species.size() : 2;
  if (ref.species_count && *ref.species_count != species) {
    issues.push_back({ref.source, "mixture.species", 0,
                      "the reference has " + std::to_string(*ref.species_count) +
                          " species, the case " + c.source + " " + std::to_string(species)});
  }
  if (ref.size_ratio && differs(*ref.size_ratio, c.mixture.size_ratio, 1e-9)) {
    issues.push_back({ref.source, "mixture.size_ratio", 0,
                      "the DEM run has r = " + fmt_g(*ref.size_ratio) + ", the case " + c.source +
                          " r = " + fmt_g(c.mixture.size_ratio)});
  }
  if (ref.large_fraction && differs(*ref.large_fraction, c.mixture.large_fraction, 1e-9)) {
    issues.push_back({ref.source, "mixture.large_fraction", 0,
                      "the DEM run has f_T = " + fmt_g(*ref.large_fraction) + ", the case " +
                          c.source + " f_T = " + fmt_g(c.mixture.large_fraction)});
  }
  if (ref.density_ratio && differs(*ref.density_ratio, c.mixture.density_ratio, 1e-9)) {
    issues.push_back({ref.source, "mixture.density_ratio", 0,
                      "the DEM run has R = rho_L/rho_S = " + fmt_g(*ref.density_ratio) +
                          ", the case " + c.source + " R = " + fmt_g(c.mixture.density_ratio)});
  }
  if (ref.inclination_deg && differs(*ref.inclination_deg, c.flow.inclination_deg, 1e-9)) {
    issues.push_back({ref.source, "mixture.inclination_deg", 0,
                      "the DEM run is at " + fmt_g(*ref.inclination_deg) + " deg, the case " +
                          c.source + " at " + fmt_g(c.flow.inclination_deg) + " deg"});
  }
  if (!issues.empty()) throw ConfigError(issues);
}

namespace {

ComparisonContext context_for(const std::string& case_source, const LoadedReference& ref,
                              bool from_reference) {
  ComparisonContext x;
  x.case_source = case_source;
  x.reference_source = ref.profile.source;
  x.height_from =
      from_reference ? "reference's surface (--height-from reference)" : "case (flow.height)";
  x.notes = ref.notes;
  x.extra = ref.steadiness;
  return x;
}

}  // namespace

CaseComparison compare_case(const Case& c, const LoadedReference& ref,
                            const CompareOptions& options) {
  check_same_scene(c, ref.profile);
  CaseComparison out;
  out.solved = c;
  if (options.height_from_reference) {
    if (!ref.profile.surface_height) {
      throw ConfigError({{ref.profile.source, "phi", 0,
                          "--height-from reference needs the reference's phi(y) falling to "
                          "half its bulk value at the surface"}});
    }
    out.solved.flow.height = *ref.profile.surface_height;
  }
  out.result = solve_case(out.solved);
  out.prediction = prediction_of(out.result, out.solved.flow.height);
  if (out.solved.mixture.multicomponent() && out.prediction.t.empty()) {
    // Three or more species: the separation of the largest and the smallest species' centres
    // from the time series, as a DEM run of N species measures it.
    separation_from_series(out.prediction, out.result.series,
                           "y_cm_" + out.solved.mixture.large_name(),
                           "y_cm_" + out.solved.mixture.small_name());
    std::vector<std::string> names;
    for (const auto& sp : out.solved.mixture.species) names.push_back(sp.name);
    centres_from_series(out.prediction, out.result.series, names);
  }
  std::string band_method;
  if (!options.band.vary.empty()) {
    const UncertaintyBand band = uncertainty_band(out.solved, out.prediction.y, options.band);
    out.prediction.f_L_low = band.f_L_low;
    out.prediction.f_L_high = band.f_L_high;
    out.prediction.u_low = band.u_low;
    out.prediction.u_high = band.u_high;
    band_method = band.method;
  }
  out.comparison = compare_profiles(out.prediction, ref.profile, options.range);
  out.context = context_for(c.source, ref, options.height_from_reference);
  if (!band_method.empty()) out.context.extra.push_back({"band", "\"" + band_method + "\""});
  for (const auto& item : out.result.summary) {
    if (item.key == "A" || item.key == "f_0L" || item.key == "surface_velocity" ||
        item.key == "phi") {
      out.context.extra.push_back(
          {"prediction_" + item.key,
           fmt_g(item.value, 8) + "   # " + item.meaning + " (" + item.unit + ")"});
    }
  }
  if (ref.profile.surface_height && std::abs(*ref.profile.surface_height - out.solved.flow.height) >
                                        0.03 * out.solved.flow.height) {
    out.context.notes.push_back(
        "the reference's surface (" + fmt_g(*ref.profile.surface_height, 4) +
        " d_S) differs from the layer height h = " + fmt_g(out.solved.flow.height, 4) +
        " by more than 3% (--height-from reference uses it)");
  }
  return out;
}

CaseComparison compare_run_directory(const std::string& dir, const LoadedReference& ref,
                                     const CompareOptions& options) {
  const fs::path case_file = fs::path(dir) / "case.resolved.yaml";
  if (!fs::exists(case_file) || !fs::exists(fs::path(dir) / "profile.csv")) {
    throw ConfigError({{dir, "", 0,
                        "not a run directory of `segrheo run` (no case.resolved.yaml and "
                        "profile.csv)"}});
  }
  if (options.height_from_reference) {
    throw ConfigError({{dir, "--height-from", 0,
                        "a finished run cannot take the reference's height: give its case "
                        "file instead"}});
  }
  CaseComparison out;
  out.solved = load_case_file(case_file.string()).value;
  check_same_scene(out.solved, ref.profile);
  // The run's own profile.csv read as a table: y, f_L, u, phi and, of three or more species,
  // f_<name> of each by the case's names; its fractions may lie a solver tolerance outside
  // [0, 1] (as read_profile_csv allows).
  ReferenceCsvOptions table;
  table.share_slack = 1e-3;
  if (out.solved.mixture.multicomponent())
    for (const auto& sp : out.solved.mixture.species) table.species.push_back(sp.name);
  ReferenceProfile p = read_reference_csv((fs::path(dir) / "profile.csv").string(), table);
  out.prediction.y = std::move(p.y);
  out.prediction.f_L = std::move(p.f_L);
  out.prediction.u = std::move(p.u);
  out.prediction.phi = std::move(p.phi);
  for (std::size_t n = 0; n < p.species_names.size(); ++n)
    out.prediction.species.push_back({p.species_names[n], std::move(p.species_f[n])});
  out.prediction.height = out.solved.flow.height;
  out.comparison = compare_profiles(out.prediction, ref.profile, options.range);
  out.context = context_for(dir, ref, false);
  // A transient run (its timeseries.csv) against a DEM run from its start: the case file would
  // be compared in time as well.
  if (!ref.profile.t.empty() && fs::exists(fs::path(dir) / "timeseries.csv")) {
    out.context.notes.push_back(
        "a finished run directory is compared on its profile, not in time: give its case file "
        "to compare the separation against time");
  }
  return out;
}

namespace {

std::vector<std::string> write_overlays(StagedOutput& out, const CaseComparison& c,
                                        const std::string& title, bool plot) {
  std::vector<std::string> notices;
  out.write("comparison.csv", comparison_csv(c.comparison));
  out.write("prediction.csv", prediction_csv(c.prediction));
  const bool transient = !c.comparison.t.empty();
  if (transient) out.write("separation.csv", separation_csv(c.comparison));
  if (plot) {
    out.write("plot.gp", comparison_plot_script(title, c.comparison, c.prediction, transient));
    const std::string notice = render_plots(out.staged(""), "plot.gp");
    if (!notice.empty()) notices.push_back(notice);
  }
  return notices;
}

}  // namespace

std::vector<std::string> write_comparison(const std::string& directory, const CaseComparison& c,
                                          const ReferenceProfile& ref, bool plot) {
  StagedOutput out(directory);
  // An ensemble's source names every run ("A + B + C"): the title names the first and the count.
  const fs::path first = ref.source.substr(0, ref.source.find(" + "));
  const std::string against =
      ref.runs > 1 ? "the mean of " + std::to_string(ref.runs) + " runs (" +
                         (first.parent_path().filename() / first.filename()).string() + ", ...)"
                   : ref.source;
  auto notices = write_overlays(
      out, c, fs::path(c.context.case_source).filename().string() + " against " + against, plot);
  out.write("comparison.yaml", comparison_yaml(c.comparison, ref, c.context));
  out.commit();
  return notices;
}

std::vector<std::string> write_fit(const std::string& directory, const ProfileFit& fit,
                                   const CaseComparison& fitted, const ReferenceProfile& ref,
                                   bool plot) {
  StagedOutput out(directory);
  auto notices = write_overlays(out, fitted,
                                "fit of " + fitted.context.case_source + " to " + ref.source, plot);
  out.write("fitted_case.yaml", resolved_case_yaml(fit.fitted));
  out.write("comparison.yaml", comparison_yaml(fitted.comparison, ref, fitted.context));
  out.write("fit.yaml", fit_yaml(fit, fitted.context));
  out.commit();
  return notices;
}

}  // namespace segrheo
