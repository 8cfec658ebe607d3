#include "segrheo/study/reference_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/gnuplot_plot.hpp"
#include "segrheo/io/staged_output.hpp"
#include "segrheo/version.hpp"

namespace segrheo {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double value_or_nan(const std::vector<double>& v, std::size_t i) {
  return i < v.size() ? v[i] : kNan;
}

// The statistics of (RA1) over differences d with combined errors s (NaN: not given).
AgreementStats stats(const std::vector<double>& d, const std::vector<double>& s) {
  AgreementStats out;
  out.points = static_cast<int>(d.size());
  if (d.empty()) return out;
  double sum2 = 0.0, chi2 = 0.0;
  int within = 0;
  bool have_errors = true;
  for (std::size_t i = 0; i < d.size(); ++i) {
    sum2 += d[i] * d[i];
    out.max_abs = std::max(out.max_abs, std::abs(d[i]));
    if (!std::isfinite(s[i])) {
      have_errors = false;
      continue;
    }
    // Both runs exactly alike in a bin (f_L = 0 in every window of both: s = 0) agree there.
    const double z = s[i] > 0.0 ? d[i] / s[i] : (d[i] == 0.0 ? 0.0 : INFINITY);
    chi2 += z * z;
    if (std::abs(z) <= 1.96) ++within;
  }
  out.rms = std::sqrt(sum2 / static_cast<double>(d.size()));
  if (have_errors) {
    out.chi2_per_point = chi2 / static_cast<double>(d.size());
    out.within_95 = static_cast<double>(within) / static_cast<double>(d.size());
  }
  return out;
}

double combined(double se_a, double se_b) { return std::sqrt(se_a * se_a + se_b * se_b); }

void stats_yaml(std::ostringstream& o, const std::string& name, const AgreementStats& s) {
  o << name << "_rms: " << yaml_number(s.rms, 8) << "\n"
    << name << "_max_abs: " << yaml_number(s.max_abs, 8) << "\n";
  if (s.chi2_per_point)
    o << name << "_chi2_per_point: " << yaml_number(*s.chi2_per_point, 8) << "\n";
  if (s.within_95) o << name << "_within_95: " << yaml_number(*s.within_95, 8) << "\n";
}

std::string agreement_csv(const ReferenceAgreement& r) {
  std::ostringstream o;
  o << "# written by " << provenance() << "\n"
    << "# segrheo compare of two references, per bin both have: b - a\n"
    << "# y [d_S]: bin centre above the base; f_L, phi [1]; u [sqrt(g d_S)]; *_se: standard "
       "errors; *_z: (b - a) / sqrt(se_a^2 + se_b^2)\n"
    << "y,f_L_a,f_L_a_se,f_L_b,f_L_b_se,f_L_diff,f_L_z,u_a,u_a_se,u_b,u_b_se,u_diff,u_z,phi_a,"
       "phi_a_se,phi_b,phi_b_se\n";
  for (const auto& b : r.bins) {
    const double fd = b.f_b - b.f_a, ud = b.u_b - b.u_a;
    o << csv_number(b.y) << "," << csv_number(b.f_a) << "," << csv_number(b.f_a_se) << ","
      << csv_number(b.f_b) << "," << csv_number(b.f_b_se) << "," << csv_number(fd) << ","
      << csv_number(fd / combined(b.f_a_se, b.f_b_se)) << "," << csv_number(b.u_a) << ","
      << csv_number(b.u_a_se) << "," << csv_number(b.u_b) << "," << csv_number(b.u_b_se) << ","
      << csv_number(ud) << "," << csv_number(ud / combined(b.u_a_se, b.u_b_se)) << ","
      << csv_number(b.phi_a) << "," << csv_number(b.phi_a_se) << "," << csv_number(b.phi_b) << ","
      << csv_number(b.phi_b_se) << "\n";
  }
  return o.str();
}

// The last two components of a path ("dem_mixture_fig2a/run"): enough to tell runs apart in a
// legend. An ensemble's source "A + B + C" (study/run_ensemble.hpp) is named by its first run.
std::string short_name(const std::string& path) {
  if (const auto plus = path.find(" + "); plus != std::string::npos) {
    std::size_t others = 0;
    for (auto at = plus; at != std::string::npos; at = path.find(" + ", at + 3)) ++others;
    return "mean of " + short_name(path.substr(0, plus)) + " and " + std::to_string(others) +
           " other run" + (others > 1 ? "s" : "");
  }
  const std::filesystem::path p(path);
  const std::filesystem::path parent = p.parent_path().filename();
  return parent.empty() ? p.filename().string() : (parent / p.filename()).string();
}

std::string agreement_plot(const ReferenceAgreement& r, const std::string& a_source,
                           const std::string& b_source) {
  const std::string a = short_name(a_source), b = short_name(b_source);
  std::ostringstream o;
  auto series = [&](int value, int se, const std::string& colour, const std::string& title,
                    const std::string& size) {
    return "'agreement.csv' using " + std::to_string(value) + ":1:(column(" + std::to_string(se) +
           ") == column(" + std::to_string(se) + ") ? 1.96*column(" + std::to_string(se) +
           ") : 0) with xerrorbars pt 7 ps " + size + " lc rgb '" + colour + "' title " +
           gnuplot_quoted(title) + " noenhanced";
  };
  o << "# gnuplot script written by segrheo compare: run `gnuplot plot.gp` in this directory.\n"
    << "set terminal pngcairo size 640,720 enhanced font 'Sans,11'\n"
    << "set datafile separator ','\nset datafile commentschars '#'\n"
    << "set datafile missing 'nan'\nset key top left\nset grid\n"
    << "set ylabel 'y / d_S'\nset yrange [" << r.y_min << ":" << r.y_max << "]\n"
    << "set title " << gnuplot_quoted("b - a: " + b + " - " + a) << " noenhanced\n"
    << "set output 'f_L.png'\nset xlabel 'f_L (large-grain volume fraction)'\n"
    << "set xrange [0:1]\n"
    << "plot " << series(2, 3, "#1f5fa8", "a: " + a, "0.7") << ", "
    << series(4, 5, "#c03020", "b: " + b + " (rms " + fmt_g(r.f_L.rms, 3) + ")", "0.45") << "\n";
  if (r.u) {
    o << "set output 'u.png'\nset xlabel 'u / sqrt(g d_S)'\nset xrange [0:*]\n"
      << "plot " << series(8, 9, "#1f5fa8", "a: " + a, "0.7") << ", "
      << series(10, 11, "#c03020", "b: " + b + " (rms " + fmt_g(r.u->rms, 3) + ")", "0.45") << "\n";
  }
  o << "unset output\n";
  return o.str();
}

}  // namespace

void check_same_scene(const ReferenceProfile& a, const ReferenceProfile& b) {
  auto differ = [](const std::optional<double>& x, const std::optional<double>& y) {
    return x && y && std::abs(*x - *y) > 1e-9 * std::max(1.0, std::abs(*x));
  };
  std::string what;
  if (a.species_count && b.species_count && *a.species_count != *b.species_count)
    what =
        std::to_string(*a.species_count) + " species against " + std::to_string(*b.species_count);
  else if (differ(a.size_ratio, b.size_ratio))
    what = "size ratio " + fmt_g(*a.size_ratio) + " against " + fmt_g(*b.size_ratio);
  else if (differ(a.large_fraction, b.large_fraction))
    what = "f_T " + fmt_g(*a.large_fraction) + " against " + fmt_g(*b.large_fraction);
  else if (differ(a.density_ratio, b.density_ratio))
    what = "density ratio " + fmt_g(*a.density_ratio) + " against " + fmt_g(*b.density_ratio);
  else if (differ(a.inclination_deg, b.inclination_deg))
    what =
        "incline " + fmt_g(*a.inclination_deg) + " against " + fmt_g(*b.inclination_deg) + " deg";
  if (!what.empty())
    throw ConfigError({{b.source, "", 0,
                        "a run of another scene than " + a.source + " (" + what +
                            "): two references are compared only for the same mixture"}});
}

ReferenceAgreement compare_references(const ReferenceProfile& a, const ReferenceProfile& b,
                                      const ComparisonOptions& options) {
  check_same_scene(a, b);
  ReferenceAgreement out;
  // Default range: from the base to the lower of the two surfaces (or of the two top bins).
  double top = std::min(a.y.empty() ? 0.0 : a.y.back(), b.y.empty() ? 0.0 : b.y.back());
  if (a.surface_height && b.surface_height) top = std::min(*a.surface_height, *b.surface_height);
  out.y_min = options.y_min.value_or(0.0);
  out.y_max = options.y_max.value_or(top);
  std::vector<std::size_t> partner(a.size(), b.size());
  std::vector<bool> b_used(b.size(), false);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (std::abs(a.y[i] - b.y[j]) <= 1e-6 * std::max(1.0, std::abs(a.y[i]))) {
        partner[i] = j;
        b_used[j] = true;
        break;
      }
    }
  }
  const auto unmatched_b = std::count(b_used.begin(), b_used.end(), false);
  const auto unmatched_a = std::count(partner.begin(), partner.end(), b.size());
  out.unmatched = static_cast<int>(unmatched_a + unmatched_b);
  if (unmatched_a == static_cast<long>(a.size()))
    throw ConfigError({{b.source, "y", 0,
                        "no bin at the height of any bin of " + a.source +
                            ": two references are compared bin by bin, on the same bins"}});
  // A single run set against an ensemble carries the run-to-run scatter the ensemble measured
  // (RE3): its block error times kappa, or the ensemble's per-bin scatter of one run.
  const bool a_single = a.runs == 1 && b.runs > 1, b_single = b.runs == 1 && a.runs > 1;
  const auto error = [](bool single, const std::vector<double>& se, std::size_t row, double scatter,
                        const std::vector<double>& run_sd, std::size_t other_row) {
    const double e = value_or_nan(se, row);
    if (!single) return e;
    return scatter > 0.0 && std::isfinite(e) ? scatter * e : value_or_nan(run_sd, other_row);
  };
  std::vector<double> fd, fs, fd_above, fs_above, ud, us, pd, ps;
  std::vector<std::pair<std::size_t, std::size_t>> rows;  // (a's, b's) of each bin compared
  const bool with_u = a.has_u() && b.has_u();
  const bool with_phi = !a.phi.empty() && !b.phi.empty();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = partner[i];
    if (j == b.size()) continue;
    if (a.y[i] < out.y_min || a.y[i] > out.y_max) {
      ++out.skipped;
      continue;
    }
    AgreementBin bin;
    bin.y = a.y[i];
    bin.f_a = a.f_L[i];
    bin.f_a_se = error(a_single, a.f_L_se, i, b.f_L_scatter, b.f_L_run_sd, j);
    bin.f_b = b.f_L[j];
    bin.f_b_se = error(b_single, b.f_L_se, j, a.f_L_scatter, a.f_L_run_sd, i);
    bin.u_a = value_or_nan(a.u, i);
    bin.u_a_se = error(a_single, a.u_se, i, b.u_scatter, b.u_run_sd, j);
    bin.u_b = value_or_nan(b.u, j);
    bin.u_b_se = error(b_single, b.u_se, j, a.u_scatter, a.u_run_sd, i);
    bin.phi_a = value_or_nan(a.phi, i);
    bin.phi_a_se = error(a_single, a.phi_se, i, b.phi_scatter, b.phi_run_sd, j);
    bin.phi_b = value_or_nan(b.phi, j);
    bin.phi_b_se = error(b_single, b.phi_se, j, a.phi_scatter, a.phi_run_sd, i);
    out.bins.push_back(bin);
    rows.emplace_back(i, j);
    fd.push_back(bin.f_b - bin.f_a);
    fs.push_back(combined(bin.f_a_se, bin.f_b_se));
    if (bin.y >= options.base_layer) {
      fd_above.push_back(fd.back());
      fs_above.push_back(fs.back());
    }
    if (with_u) {
      ud.push_back(bin.u_b - bin.u_a);
      us.push_back(combined(bin.u_a_se, bin.u_b_se));
    }
    if (with_phi) {
      pd.push_back(bin.phi_b - bin.phi_a);
      ps.push_back(combined(bin.phi_a_se, bin.phi_b_se));
    }
  }
  if (out.bins.empty())
    throw ConfigError({{b.source, "y", 0,
                        "no bin both references have in [" + fmt_g(out.y_min) + ", " +
                            fmt_g(out.y_max) + "] d_S"}});
  out.f_L = stats(fd, fs);
  out.f_L_above_base = stats(fd_above, fs_above);
  if (with_u) out.u = stats(ud, us);
  if (with_phi) out.phi = stats(pd, ps);
  for (std::size_t n = 0; n < a.species_names.size() && n < a.species_f.size(); ++n) {
    const auto at = std::find(b.species_names.begin(), b.species_names.end(), a.species_names[n]);
    const auto m = static_cast<std::size_t>(at - b.species_names.begin());
    if (at == b.species_names.end() || m >= b.species_f.size()) continue;
    std::vector<double> d, s;
    for (const auto& [i, j] : rows) {
      d.push_back(b.species_f[m].at(j) - a.species_f[n].at(i));
      const auto se = [](const ReferenceProfile& r, std::size_t k, std::size_t row) {
        return k < r.species_f_se.size() ? value_or_nan(r.species_f_se[k], row) : kNan;
      };
      s.push_back(combined(se(a, n, i), se(b, m, j)));
    }
    out.species.emplace_back(a.species_names[n], stats(d, s));
  }
  if (out.unmatched > 0)
    out.notes.push_back(std::to_string(out.unmatched) +
                        " bin(s) of one reference have no partner at the same height in the other "
                        "(left out)");
  return out;
}

std::vector<std::string> write_agreement(
    const std::string& directory, const ReferenceAgreement& r, const ReferenceProfile& a,
    const ReferenceProfile& b, const std::vector<std::pair<std::string, std::string>>& context,
    bool plot) {
  std::ostringstream o;
  o << "# segrheo compare: two references of one scene, b - a per bin both have "
       "(agreement.csv).\n"
       "# s = sqrt(se_a^2 + se_b^2); chi2_per_point = mean ((b - a) / s)^2; within_95 = share "
       "of bins with |b - a| <= 1.96 s\n"
       "# (agreement within the error bars: chi2_per_point near 1, within_95 near 0.95).\n"
       "# Units: y in d_S; u in sqrt(g d_S); f_L and phi dimensionless.\n"
    << "written_by: " << yaml_quoted(provenance()) << "\n"
    << "a: " << yaml_quoted(a.source) << "\n";
  if (!a.averaging.empty()) o << "a_averaging: " << yaml_quoted(a.averaging) << "\n";
  o << "b: " << yaml_quoted(b.source) << "\n";
  if (!b.averaging.empty()) o << "b_averaging: " << yaml_quoted(b.averaging) << "\n";
  for (const auto& [tag, x] : {std::pair{"a", &a}, std::pair{"b", &b}})
    if (x->runs > 1)
      o << tag << "_runs: " << x->runs
        << "   # an ensemble: the runs' mean, its errors from their scatter (RE1-RE3)\n";
  if ((a.runs > 1) != (b.runs > 1)) {
    const ReferenceProfile& e = a.runs > 1 ? a : b;
    const auto factor = [](double k) {
      return k > 0.0 ? yaml_number(k, 4) : std::string("per bin");
    };
    o << "single_run_error: {f_L: " << factor(e.f_L_scatter) << ", u: " << factor(e.u_scatter)
      << ", phi: " << factor(e.phi_scatter)
      << "}   # the single run's block error times the ensemble's kappa (RE3)\n";
  }
  o << "y_range: [" << yaml_number(r.y_min, 8) << ", " << yaml_number(r.y_max, 8)
    << "]   # d_S above the base\n"
    << "points: " << r.bins.size() << "\n"
    << "unmatched_bins: " << r.unmatched << "\n"
    << "skipped_bins: " << r.skipped << "   # matched, outside y_range\n";
  stats_yaml(o, "f_L", r.f_L);
  stats_yaml(o, "f_L_above_base_layer", r.f_L_above_base);
  if (r.u) stats_yaml(o, "u", *r.u);
  if (r.phi) stats_yaml(o, "phi", *r.phi);
  for (const auto& [name, s] : r.species) stats_yaml(o, "f_" + name, s);
  for (const auto& [key, value] : context) o << key << ": " << value << "\n";
  if (!r.notes.empty()) {
    o << "notes:\n";
    for (const auto& n : r.notes) o << "  - " << yaml_quoted(n) << "\n";
  }
  StagedOutput out(directory);
  std::vector<std::string> notices;
  out.write("agreement.csv", agreement_csv(r));
  if (plot) {
    out.write("plot.gp", agreement_plot(r, a.source, b.source));
    const std::string notice = render_plots(out.staged(""), "plot.gp");
    if (!notice.empty()) notices.push_back(notice);
  }
  out.write("agreement.yaml", o.str());
  out.commit();
  return notices;
}

}  // namespace segrheo
