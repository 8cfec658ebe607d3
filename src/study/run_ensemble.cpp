#include "segrheo/study/run_ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/study/reference_agreement.hpp"

namespace segrheo {
namespace {

bool same_height(double a, double b) {
  return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a));
}

// Where one quantity's values and standard errors sit in a profile.
struct Columns {
  std::function<const std::vector<double>&(const ReferenceProfile&)> value, error;
};

// RE1-RE3 for one quantity over the common bins (index[i][k]: run i's row of common bin k):
// fills mean, se, sd; returns RE2.
RunScatter combine(std::span<const ReferenceProfile> runs,
                   const std::vector<std::vector<std::size_t>>& index, const Columns& c,
                   std::vector<double>& mean, std::vector<double>& se, std::vector<double>& sd) {
  const std::size_t n = runs.size(), bins = index.front().size();
  const double nd = static_cast<double>(n);
  RunScatter s;
  s.bins = static_cast<int>(bins);
  s.pooled = std::all_of(runs.begin(), runs.end(),
                         [&](const ReferenceProfile& r) { return !c.error(r).empty(); });
  std::vector<double> v(bins), w(bins, 0.0);
  mean.assign(bins, 0.0);
  double sum_v = 0.0, sum_w = 0.0;
  for (std::size_t k = 0; k < bins; ++k) {
    for (std::size_t i = 0; i < n; ++i) mean[k] += c.value(runs[i])[index[i][k]] / nd;
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = c.value(runs[i])[index[i][k]] - mean[k];
      ss += d * d;
      if (s.pooled) {
        const double e = c.error(runs[i])[index[i][k]];
        w[k] += e * e / nd;
      }
    }
    v[k] = ss / (nd - 1.0);
    sum_v += v[k];
    sum_w += w[k];
  }
  if (s.pooled && sum_w > 0.0) {
    s.ratio = sum_v / sum_w;
    s.kappa2 = std::max(1.0, s.ratio);
  } else {
    s.pooled = false;
  }
  se.resize(bins);
  sd.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    const double var_run = s.pooled ? s.kappa2 * w[k] : v[k];
    sd[k] = std::sqrt(var_run);
    se[k] = std::sqrt(var_run / nd);
  }
  return s;
}

const std::vector<double>& f_value(const ReferenceProfile& r) { return r.f_L; }
const std::vector<double>& f_error(const ReferenceProfile& r) { return r.f_L_se; }
const std::vector<double>& u_value(const ReferenceProfile& r) { return r.u; }
const std::vector<double>& u_error(const ReferenceProfile& r) { return r.u_se; }
const std::vector<double>& phi_value(const ReferenceProfile& r) { return r.phi; }
const std::vector<double>& phi_error(const ReferenceProfile& r) { return r.phi_se; }

std::string describe(const char* name, const RunScatter& s) {
  if (!s.pooled) return std::string(name) + ": per bin (no block errors)";
  return std::string(name) + " " + fmt_g(s.kappa2, 3);
}

// The runs' centres of mass against time, averaged when all have them at the same times.
void average_centres(std::span<const ReferenceProfile> runs, ReferenceProfile& out,
                     std::vector<std::string>& notes) {
  const ReferenceProfile& first = runs.front();
  if (first.t.empty()) return;
  for (const auto& r : runs) {
    const bool same = r.t.size() == first.t.size() &&
                      std::equal(r.t.begin(), r.t.end(), first.t.begin(), same_height);
    if (!same) {
      notes.push_back(
          "the runs' centres of mass are not at the same times: the ensemble has no "
          "time series");
      return;
    }
  }
  const double n = static_cast<double>(runs.size());
  out.t = first.t;
  out.centre_large.assign(first.t.size(), 0.0);
  out.centre_small.assign(first.t.size(), 0.0);
  for (const auto& r : runs) {
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      out.centre_large[k] += r.centre_large[k] / n;
      out.centre_small[k] += r.centre_small[k] / n;
    }
  }
  // Every species' centre too where every run has them (three or more species).
  const bool each = std::all_of(runs.begin(), runs.end(), [&](const ReferenceProfile& r) {
    return !r.species_centre.empty() && r.species_centre.size() == first.species_centre.size() &&
           std::all_of(r.species_centre.begin(), r.species_centre.end(),
                       [&](const std::vector<double>& c) { return c.size() == r.t.size(); });
  });
  if (!each) return;
  out.species_centre.assign(first.species_centre.size(), std::vector<double>(first.t.size(), 0.0));
  for (const auto& r : runs)
    for (std::size_t s = 0; s < r.species_centre.size(); ++s)
      for (std::size_t k = 0; k < r.t.size(); ++k)
        out.species_centre[s][k] += r.species_centre[s][k] / n;
}

}  // namespace

RunEnsemble combine_runs(std::span<const ReferenceProfile> runs) {
  if (runs.size() < 2) throw std::invalid_argument("combine_runs: an ensemble needs two runs");
  const ReferenceProfile& first = runs.front();
  for (std::size_t i = 1; i < runs.size(); ++i) check_same_scene(first, runs[i]);

  // The bins of the first run that every run has, and each run's row of them.
  std::vector<std::vector<std::size_t>> index(runs.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    std::vector<std::size_t> rows{k};
    for (std::size_t i = 1; i < runs.size(); ++i) {
      const auto& y = runs[i].y;
      const auto it =
          std::find_if(y.begin(), y.end(), [&](double yi) { return same_height(yi, first.y[k]); });
      if (it == y.end()) break;
      rows.push_back(static_cast<std::size_t>(it - y.begin()));
    }
    if (rows.size() < runs.size()) continue;
    for (std::size_t i = 0; i < runs.size(); ++i) index[i].push_back(rows[i]);
  }
  const std::size_t bins = index.front().size();
  if (bins == 0)
    throw ConfigError({{runs[1].source, "y", 0,
                        "no bin at the height of any bin of " + first.source +
                            ": runs are combined bin by bin, on the same bins"}});

  RunEnsemble out;
  ReferenceProfile& p = out.profile;
  p.runs = static_cast<int>(runs.size());
  p.size_ratio = first.size_ratio;
  p.large_fraction = first.large_fraction;
  p.density_ratio = first.density_ratio;
  p.inclination_deg = first.inclination_deg;
  p.species_count = first.species_count;
  for (std::size_t k = 0; k < bins; ++k) p.y.push_back(first.y[index[0][k]]);
  for (std::size_t i = 0; i < runs.size(); ++i) p.source += (i > 0 ? " + " : "") + runs[i].source;

  out.f_L = combine(runs, index, {f_value, f_error}, p.f_L, p.f_L_se, p.f_L_run_sd);
  p.f_L_scatter = out.f_L.pooled ? std::sqrt(out.f_L.kappa2) : 0.0;
  const auto all_have = [&](const std::vector<double>& (*value)(const ReferenceProfile&)) {
    return std::all_of(runs.begin(), runs.end(),
                       [&](const ReferenceProfile& r) { return !value(r).empty(); });
  };
  if (all_have(u_value)) {
    out.u = combine(runs, index, {u_value, u_error}, p.u, p.u_se, p.u_run_sd);
    p.u_scatter = out.u.pooled ? std::sqrt(out.u.kappa2) : 0.0;
  }
  if (all_have(phi_value)) {
    out.phi = combine(runs, index, {phi_value, phi_error}, p.phi, p.phi_se, p.phi_run_sd);
    p.phi_scatter = out.phi.pooled ? std::sqrt(out.phi.kappa2) : 0.0;
  }

  // The surface: the runs' mean where every run has one, else the mean profile's own.
  const bool surfaces = std::all_of(runs.begin(), runs.end(), [](const ReferenceProfile& r) {
    return r.surface_height.has_value();
  });
  if (surfaces) {
    double s = 0.0;
    for (const auto& r : runs) s += *r.surface_height / static_cast<double>(runs.size());
    p.surface_height = s;
  } else {
    p.surface_height = half_bulk_height(p.y, p.phi);
  }
  average_centres(runs, p, out.notes);

  p.averaging = "mean of " + std::to_string(runs.size()) +
                " independent runs over their common bins, standard errors from the runs' "
                "scatter (docs/theory.md, RE1-RE3; kappa^2 " +
                describe("f_L", out.f_L) + (p.has_u() ? ", " + describe("u", out.u) : "") +
                (p.phi.empty() ? "" : ", " + describe("phi", out.phi)) + ")";
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].averaging.empty())
      p.averaging += "; run " + std::to_string(i + 1) + ": " + runs[i].averaging;
  // Three or more species: each one's share as f_L, matched by name (a DEM run lists its
  // species smallest first, a CSV file in its columns' order).
  const auto column_of = [](const ReferenceProfile& r, const std::string& name) {
    const auto at = std::find(r.species_names.begin(), r.species_names.end(), name);
    return static_cast<std::size_t>(at - r.species_names.begin());
  };
  const bool same_species = std::all_of(runs.begin(), runs.end(), [&](const ReferenceProfile& r) {
    return r.species_names.size() == first.species_names.size() &&
           r.species_f.size() == r.species_names.size() &&
           r.species_f_se.size() == r.species_names.size() &&
           std::all_of(first.species_names.begin(), first.species_names.end(),
                       [&](const std::string& name) {
                         return column_of(r, name) < r.species_names.size();
                       });
  });
  if (!first.species_f.empty() && same_species) {
    p.species_names = first.species_names;
    const std::size_t n_species = first.species_f.size();
    p.species_f.resize(n_species);
    p.species_f_se.resize(n_species);
    std::vector<double> sd;
    for (std::size_t n = 0; n < n_species; ++n) {
      const std::string& name = first.species_names[n];
      const auto value = [&](const ReferenceProfile& r) -> const std::vector<double>& {
        return r.species_f[column_of(r, name)];
      };
      const auto error = [&](const ReferenceProfile& r) -> const std::vector<double>& {
        return r.species_f_se[column_of(r, name)];
      };
      (void)combine(runs, index, {value, error}, p.species_f[n], p.species_f_se[n], sd);
    }
  } else if (!first.species_f.empty()) {
    out.notes.push_back("the runs name other species: their shares are not combined");
  }
  const std::size_t dropped = first.size() - bins;
  if (dropped > 0)
    out.notes.push_back(std::to_string(dropped) + " bin(s) of " + first.source +
                        " are not in every run (left out of the ensemble)");
  if (!out.f_L.pooled)
    out.notes.push_back(
        "a run gives no standard errors of f_L: the ensemble's errors are each "
        "bin's own scatter of " +
        std::to_string(runs.size()) + " runs (" + std::to_string(runs.size() - 1) +
        " degree(s) of freedom)");
  else if (out.f_L.ratio > 1.5)
    out.notes.push_back("the runs scatter by more than their block errors say: kappa^2 = " +
                        fmt_g(out.f_L.ratio, 3) +
                        " for f_L (RE2); each run's own error bars "
                        "are too small by a factor of " +
                        fmt_g(std::sqrt(out.f_L.ratio), 3));
  return out;
}

}  // namespace segrheo
