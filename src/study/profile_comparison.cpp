#include "segrheo/study/profile_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"

namespace segrheo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SeriesStats stats(const std::vector<double>& d, const std::vector<double>& se) {
  SeriesStats s;
  double sum2 = 0.0, chi2 = 0.0;
  bool all_se = !se.empty();
  for (std::size_t k = 0; k < d.size(); ++k) {
    sum2 += d[k] * d[k];
    s.max_abs = std::max(s.max_abs, std::abs(d[k]));
    if (all_se && std::isfinite(se[k]) && se[k] > 0.0) {
      chi2 += (d[k] / se[k]) * (d[k] / se[k]);
    } else {
      all_se = false;
    }
  }
  s.rms = d.empty() ? kNaN : std::sqrt(sum2 / static_cast<double>(d.size()));
  if (all_se && !d.empty()) s.chi2_per_point = chi2 / static_cast<double>(d.size());
  return s;
}

// Centres of mass of the large and the small grains' volume fractions f and 1 - f on y
// (trapezoids; the continuum's phi is nearly uniform, so f stands for the volume share).
double separation_of(const std::vector<double>& y, const std::vector<double>& f) {
  double vl = 0.0, yl = 0.0, vs = 0.0, ys = 0.0;
  for (std::size_t k = 1; k < y.size(); ++k) {
    const double dy = y[k] - y[k - 1];
    const double fm = 0.5 * (f[k] + f[k - 1]), ym = 0.5 * (y[k] + y[k - 1]);
    vl += fm * dy;
    yl += fm * ym * dy;
    vs += (1.0 - fm) * dy;
    ys += (1.0 - fm) * ym * dy;
  }
  return (vl > 0.0 ? yl / vl : 0.0) - (vs > 0.0 ? ys / vs : 0.0);
}

}  // namespace

double interpolate(const std::vector<double>& x, const std::vector<double>& v, double q) {
  if (x.empty()) return kNaN;
  if (q <= x.front()) return v.front();
  if (q >= x.back()) return v.back();
  const auto it = std::upper_bound(x.begin(), x.end(), q);
  const auto k = static_cast<std::size_t>(it - x.begin());
  const double w = (q - x[k - 1]) / (x[k] - x[k - 1]);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

Prediction prediction_of(const SolverResult& result, double height) {
  Prediction p;
  p.y = result.profile.y;
  p.f_L = result.profile.f_L;
  p.u = result.profile.u;
  p.phi = result.profile.phi;
  p.species = result.profile.species;
  p.height = height;
  const auto& map = result.map;
  for (std::size_t k = 0; k < map.times.size(); ++k) {
    // The map holds cell centres; the walls' values are the nearest cells'.
    std::vector<double> y{0.0}, f{map.f[k].front()};
    y.insert(y.end(), map.y.begin(), map.y.end());
    f.insert(f.end(), map.f[k].begin(), map.f[k].end());
    y.push_back(height);
    f.push_back(map.f[k].back());
    p.t.push_back(map.times[k]);
    p.separation.push_back(separation_of(y, f));
  }
  return p;
}

void separation_from_series(Prediction& p, const TimeSeries& series,
                            const std::string& large_column, const std::string& small_column) {
  std::size_t t = series.columns.size(), large = t, small = t;
  for (std::size_t k = 0; k < series.columns.size(); ++k) {
    const std::string& name = series.columns[k].name;
    if (name == "t") t = k;
    if (name == large_column) large = k;
    if (name == small_column) small = k;
  }
  if (t == series.columns.size() || large == series.columns.size() ||
      small == series.columns.size())
    return;
  p.t.clear();
  p.separation.clear();
  for (const auto& row : series.rows) {
    p.t.push_back(row.at(t));
    p.separation.push_back(row.at(large) - row.at(small));
  }
}

void centres_from_series(Prediction& p, const TimeSeries& series,
                         const std::vector<std::string>& names) {
  p.centres.clear();
  std::size_t t = series.columns.size();
  for (std::size_t k = 0; k < series.columns.size(); ++k)
    if (series.columns[k].name == "t") t = k;
  if (t == series.columns.size()) return;
  for (const auto& name : names) {
    for (std::size_t k = 0; k < series.columns.size(); ++k) {
      if (series.columns[k].name != "y_cm_" + name) continue;
      SpeciesColumn c{name, {}};
      for (const auto& row : series.rows) c.values.push_back(row.at(k));
      p.centres.push_back(std::move(c));
    }
  }
  // The centres are on the series' times: they must be the prediction's.
  if (!p.centres.empty() && p.t.size() != series.rows.size()) p.centres.clear();
}

ProfileComparison compare_profiles(const Prediction& pred, const ReferenceProfile& ref,
                                   const ComparisonOptions& options) {
  ProfileComparison out;
  out.height = pred.height;
  out.y_min = options.y_min.value_or(0.0);
  out.y_max = options.y_max.value_or(pred.height);
  if (out.y_max > pred.height * (1.0 + 1e-12)) {
    throw ConfigError({{ref.source, "--y-max", 0,
                        "y_max = " + fmt_g(out.y_max) +
                            " lies above the layer (h = " + fmt_g(pred.height) + ")"}});
  }
  if (!(out.y_max > out.y_min)) {
    throw ConfigError(
        {{ref.source, "--y-min", 0,
          "empty range: y_min = " + fmt_g(out.y_min) + " >= y_max = " + fmt_g(out.y_max)}});
  }
  const bool has_f_se = ref.f_L_se.size() == ref.size();
  const bool has_u = ref.u.size() == ref.size() && !pred.u.empty();
  const bool has_u_se = has_u && ref.u_se.size() == ref.size();
  const bool has_phi =
      ref.phi.size() == ref.size() && pred.phi.size() == pred.y.size() && !pred.phi.empty();
  const bool band = pred.f_L_low.size() == pred.y.size() && !pred.y.empty();
  std::vector<double> df, dfse, df_base, dfse_base, du, duse, dphi;
  int f_in = 0, u_in = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double y = ref.y[k];
    if (y < out.y_min || y > out.y_max) {
      ++out.skipped;
      continue;
    }
    ComparedBin b;
    b.y = y;
    b.line = k < ref.lines.size() ? ref.lines[k] : 0;
    b.f_ref = ref.f_L[k];
    b.f_se = has_f_se ? ref.f_L_se[k] : kNaN;
    b.f_pred = interpolate(pred.y, pred.f_L, y);
    b.u_ref = has_u ? ref.u[k] : kNaN;
    b.u_se = has_u_se ? ref.u_se[k] : kNaN;
    b.u_pred = has_u ? interpolate(pred.y, pred.u, y) : kNaN;
    b.phi_ref = has_phi ? ref.phi[k] : kNaN;
    b.phi_pred = has_phi ? interpolate(pred.y, pred.phi, y) : kNaN;
    if (has_phi) dphi.push_back(b.phi_pred - b.phi_ref);
    if (band) {
      const double se = has_f_se ? ref.f_L_se[k] : 0.0;
      b.f_in_band = b.f_ref >= interpolate(pred.y, pred.f_L_low, y) - 1.96 * se &&
                    b.f_ref <= interpolate(pred.y, pred.f_L_high, y) + 1.96 * se;
      f_in += b.f_in_band ? 1 : 0;
      if (has_u && pred.u_low.size() == pred.y.size()) {
        const double use = has_u_se ? ref.u_se[k] : 0.0;
        b.u_in_band = b.u_ref >= interpolate(pred.y, pred.u_low, y) - 1.96 * use &&
                      b.u_ref <= interpolate(pred.y, pred.u_high, y) + 1.96 * use;
        u_in += b.u_in_band ? 1 : 0;
      }
    }
    df.push_back(b.f_pred - b.f_ref);
    dfse.push_back(b.f_se);
    if (y >= options.base_layer) {
      df_base.push_back(b.f_pred - b.f_ref);
      dfse_base.push_back(b.f_se);
    }
    if (has_u) {
      du.push_back(b.u_pred - b.u_ref);
      duse.push_back(b.u_se);
    }
    out.bins.push_back(b);
  }
  if (out.bins.empty()) {
    throw ConfigError({{ref.source, "y", 0,
                        "no reference bin in the range [" + fmt_g(out.y_min) + ", " +
                            fmt_g(out.y_max) + "] d_S"}});
  }
  out.f_L = stats(df, has_f_se ? dfse : std::vector<double>{});
  out.f_L_above_base = stats(df_base, has_f_se ? dfse_base : std::vector<double>{});
  if (has_u) out.u = stats(du, has_u_se ? duse : std::vector<double>{});
  if (has_phi) out.phi = stats(dphi, {});
  if (band) {
    const auto n = static_cast<double>(out.bins.size());
    out.f_in_band_share = f_in / n;
    if (has_u && pred.u_low.size() == pred.y.size()) out.u_in_band_share = u_in / n;
  }
  // Each species both name: its share over the bins compared above.
  for (const auto& column : pred.species) {
    const auto at = std::find(ref.species_names.begin(), ref.species_names.end(), column.name);
    if (at == ref.species_names.end()) {
      out.unmatched_species.push_back(column.name);
      continue;
    }
    const auto n = static_cast<std::size_t>(at - ref.species_names.begin());
    if (n >= ref.species_f.size()) continue;
    if (column.values.size() != pred.y.size() || ref.species_f[n].size() != ref.size())
      throw std::invalid_argument("compare_profiles: species " + column.name +
                                  " has not one value per height");
    ComparedSpecies sp;
    sp.name = column.name;
    const bool with_se = n < ref.species_f_se.size() && ref.species_f_se[n].size() == ref.size();
    std::vector<double> d;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      if (ref.y[k] < out.y_min || ref.y[k] > out.y_max) continue;
      sp.reference.push_back(ref.species_f[n][k]);
      sp.se.push_back(with_se ? ref.species_f_se[n][k] : kNaN);
      sp.prediction.push_back(interpolate(pred.y, column.values, ref.y[k]));
      d.push_back(sp.prediction.back() - sp.reference.back());
    }
    sp.stats = stats(d, with_se ? sp.se : std::vector<double>{});
    out.species.push_back(std::move(sp));
  }
  for (const auto& name : ref.species_names) {
    const bool named = std::any_of(pred.species.begin(), pred.species.end(),
                                   [&](const SpeciesColumn& c) { return c.name == name; });
    if (!named) out.unmatched_species.push_back(name);
  }
  if (!ref.t.empty() && !pred.t.empty()) {
    double sum2 = 0.0;
    for (std::size_t k = 0; k < ref.t.size(); ++k) {
      if (ref.t[k] < pred.t.front() || ref.t[k] > pred.t.back()) continue;
      const double s_ref = ref.centre_large[k] - ref.centre_small[k];
      const double s_pred = interpolate(pred.t, pred.separation, ref.t[k]);
      out.t.push_back(ref.t[k]);
      out.s_ref.push_back(s_ref);
      out.s_pred.push_back(s_pred);
      sum2 += (s_pred - s_ref) * (s_pred - s_ref);
    }
    if (!out.t.empty()) out.separation_rms = std::sqrt(sum2 / static_cast<double>(out.t.size()));
    const auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (out.t.size() >= 4 && finite(out.s_ref) && finite(out.s_pred)) {
      out.separation_fit_ref = fit_plateau(out.t, out.s_ref);
      out.separation_fit_pred = fit_plateau(out.t, out.s_pred);
    }
    // Each pair adjacent in size (the reference's order, smallest first) that both sides have.
    const auto centre_of = [&](const std::string& name) -> const SpeciesColumn* {
      for (const auto& c : pred.centres)
        if (c.name == name && c.values.size() == pred.t.size()) return &c;
      return nullptr;
    };
    const std::size_t n_species =
        ref.species_centre.size() == ref.species_names.size() ? ref.species_names.size() : 0;
    for (std::size_t n = 0; n + 1 < n_species; ++n) {
      const SpeciesColumn* lower = centre_of(ref.species_names[n]);
      const SpeciesColumn* upper = centre_of(ref.species_names[n + 1]);
      if (!lower || !upper || ref.species_centre[n].size() != ref.t.size() ||
          ref.species_centre[n + 1].size() != ref.t.size())
        continue;
      ComparedSeparation s;
      s.lower = lower->name;
      s.upper = upper->name;
      double pair_sum2 = 0.0;
      for (std::size_t k = 0; k < ref.t.size(); ++k) {
        if (ref.t[k] < pred.t.front() || ref.t[k] > pred.t.back()) continue;
        s.s_ref.push_back(ref.species_centre[n + 1][k] - ref.species_centre[n][k]);
        s.s_pred.push_back(interpolate(pred.t, upper->values, ref.t[k]) -
                           interpolate(pred.t, lower->values, ref.t[k]));
        pair_sum2 += (s.s_pred.back() - s.s_ref.back()) * (s.s_pred.back() - s.s_ref.back());
      }
      if (s.s_ref.empty()) continue;
      s.rms = std::sqrt(pair_sum2 / static_cast<double>(s.s_ref.size()));
      if (s.s_ref.size() >= 4 && finite(s.s_ref) && finite(s.s_pred)) {
        const std::size_t from = separation_turning_point(s.s_ref);
        s.overshoots = from > 0;
        s.fit_ref = fit_plateau(std::span(out.t).subspan(from), std::span(s.s_ref).subspan(from));
        s.fit_pred = fit_plateau(out.t, s.s_pred);
      }
      out.pair_separations.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace segrheo
