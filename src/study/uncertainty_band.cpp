#include "segrheo/study/uncertainty_band.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "segrheo/format.hpp"
#include "segrheo/study/case_parameters.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/profile_comparison.hpp"

namespace segrheo {
namespace {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(at));
  const double w = at - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1.0 - w) + v[k + 1] * w : v[k];
}

}  // namespace

VariedParameter parse_varied_parameter(const std::string& text) {
  const auto eq = text.find('=');
  const auto colon = text.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || colon == std::string::npos || eq == 0) {
    throw std::invalid_argument("'" + text +
                                "': expected KEY=LOW:HIGH, e.g. "
                                "segregation.neutral_mass=3.75:5.15");
  }
  VariedParameter v;
  v.key = text.substr(0, eq);
  try {
    std::size_t used = 0;
    const std::string lo = text.substr(eq + 1, colon - eq - 1), hi = text.substr(colon + 1);
    v.low = std::stod(lo, &used);
    if (used != lo.size()) throw std::invalid_argument(lo);
    v.high = std::stod(hi, &used);
    if (used != hi.size()) throw std::invalid_argument(hi);
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + text + "': LOW and HIGH must be numbers");
  }
  return v;
}

UncertaintyBand uncertainty_band(const Case& c, const std::vector<double>& y,
                                 const BandOptions& o) {
  if (o.samples < 20) throw std::invalid_argument("uncertainty band: at least 20 samples");
  for (const auto& v : o.vary) {
    const double value = case_parameter(c, v.key);
    if (!(v.low <= value && value <= v.high && v.low < v.high)) {
      throw std::invalid_argument("uncertainty band: the interval [" + fmt_g(v.low) + ", " +
                                  fmt_g(v.high) + "] of " + v.key +
                                  " does not hold the case's value " + fmt_g(value));
    }
  }
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<double>> f(y.size()), u(y.size());
  UncertaintyBand band;
  for (int s = 0; s < o.samples; ++s) {
    Case trial = c;
    for (const auto& v : o.vary) {
      const double value = case_parameter(c, v.key), z = normal(rng);
      set_case_parameter(trial, v.key,
                         value + z * (z < 0.0 ? value - v.low : v.high - value) / 1.96);
    }
    try {
      check_case_parameters(trial);
      const SolverResult r = solve_case(trial);
      for (std::size_t k = 0; k < y.size(); ++k) {
        f[k].push_back(interpolate(r.profile.y, r.profile.f_L, y[k]));
        u[k].push_back(interpolate(r.profile.y, r.profile.u, y[k]));
      }
      ++band.used;
    } catch (const std::exception&) {
      ++band.refused;
    }
  }
  if (band.used < o.samples / 2) {
    throw std::invalid_argument("uncertainty band: " + std::to_string(band.refused) + " of " +
                                std::to_string(o.samples) +
                                " draws fall outside the models' ranges: narrower intervals");
  }
  for (std::size_t k = 0; k < y.size(); ++k) {
    band.f_L_low.push_back(quantile(f[k], 0.025));
    band.f_L_high.push_back(quantile(f[k], 0.975));
    band.u_low.push_back(quantile(u[k], 0.025));
    band.u_high.push_back(quantile(u[k], 0.975));
  }
  std::string keys;
  for (const auto& v : o.vary) {
    keys +=
        (keys.empty() ? "" : ", ") + v.key + " in [" + fmt_g(v.low) + ", " + fmt_g(v.high) + "]";
  }
  band.method = "sampling: " + std::to_string(band.used) + " solves (" +
                std::to_string(band.refused) +
                " draws refused), independent split normals on the 95% intervals " + keys +
                "; pointwise 2.5-97.5% quantiles; correlations not modelled";
  return band;
}

}  // namespace segrheo
