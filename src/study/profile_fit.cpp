#include "segrheo/study/profile_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/study/case_parameters.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/least_squares.hpp"

namespace segrheo {
namespace {

Case with(const Case& c, const std::vector<std::string>& keys, const Eigen::VectorXd& x) {
  Case out = c;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    set_case_parameter(out, keys[k], x[static_cast<Eigen::Index>(k)]);
  }
  check_case_parameters(out);  // a trial outside the models' ranges is refused
  return out;
}

std::optional<double> summary_A(const SolverResult& r) {
  for (const auto& item : r.summary) {
    if (item.key == "A") return item.value;
  }
  return std::nullopt;
}

}  // namespace

ProfileFit fit_case(const Case& c, const ReferenceProfile& ref, const FitOptions& options) {
  if (options.free.empty()) throw std::invalid_argument("fit: no free parameter (--free)");
  ProfileFit out;
  const auto n = static_cast<Eigen::Index>(options.free.size());
  Eigen::VectorXd start(n), step(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    start[k] = case_parameter(c, options.free[static_cast<std::size_t>(k)]);
    step[k] = 1e-3 * std::max(std::abs(start[k]), 1e-2);
  }
  const SolverResult first = solve_case(c);
  out.before = compare_profiles(prediction_of(first, c.flow.height), ref, options.range);
  const auto bins = static_cast<Eigen::Index>(out.before.bins.size());
  const bool on_u = options.on_u && out.before.u.has_value();
  if (options.on_u && !on_u) {
    out.notes.push_back("the reference has no u: fitted on f_L alone");
  }
  double u_scale = 0.0;
  for (const auto& b : out.before.bins) u_scale = std::max(u_scale, std::abs(b.u_ref));
  if (on_u && !(u_scale > 0.0)) u_scale = 1.0;
  // Three or more species: the shares in every bin, so that the pairs' parameters are fitted on
  // the whole composition. Both sides' shares sum to 1 in each bin, so N - 1 of them carry all
  // of it: the first species compared is left out, which keeps the residual variance RSS /
  // (m - n) of the intervals right.
  const auto compared = static_cast<Eigen::Index>(out.before.species.size());
  const Eigen::Index species = compared > 1 ? compared - 1 : 0;
  for (const auto& sp : out.before.species)
    if (static_cast<Eigen::Index>(sp.reference.size()) != bins)
      throw std::runtime_error("fit: a species' bins are not the compared bins");
  if (species > 0)
    out.notes.push_back("fitted on the shares of " + std::to_string(species) + " of the " +
                        std::to_string(compared) + " species in every bin (all but " +
                        out.before.species.front().name + ", which the others fix)");
  const Eigen::Index f_rows = species > 0 ? species * bins : bins;
  const Eigen::Index m = on_u ? f_rows + bins : f_rows;
  if (m <= n) {
    throw ConfigError({{ref.source, "y", 0,
                        std::to_string(m) + " residuals for " + std::to_string(n) +
                            " free parameters: too few reference bins in the range"}});
  }
  const auto residual = [&](const Eigen::VectorXd& x) {
    const Case trial = with(c, options.free, x);
    const SolverResult r = solve_case(trial);
    const ProfileComparison cmp =
        compare_profiles(prediction_of(r, trial.flow.height), ref, options.range);
    if (static_cast<Eigen::Index>(cmp.bins.size()) != bins) {
      throw std::runtime_error("fit: the bins in range changed with the parameters");
    }
    if (static_cast<Eigen::Index>(cmp.species.size()) != compared) {
      throw std::runtime_error("fit: the species compared changed with the parameters");
    }
    Eigen::VectorXd res(m);
    for (Eigen::Index k = 0; k < bins; ++k) {
      const auto& b = cmp.bins[static_cast<std::size_t>(k)];
      if (species == 0) res[k] = b.f_pred - b.f_ref;
      for (Eigen::Index s = 0; s < species; ++s)
        res[s * bins + k] =
            cmp.species[static_cast<std::size_t>(s + 1)].difference(static_cast<std::size_t>(k));
      if (on_u) res[f_rows + k] = (b.u_pred - b.u_ref) / u_scale;
    }
    return res;
  };
  const LeastSquaresResult lsq = least_squares(residual, start, m, step);
  out.converged = lsq.converged;
  out.status = lsq.status;
  out.condition = lsq.condition;
  out.points = static_cast<int>(bins);
  out.fitted = with(c, options.free, lsq.x);
  const double t = t_quantile_975(std::max(1, lsq.dof));
  std::vector<std::string> undetermined;
  for (Eigen::Index k = 0; k < n; ++k) {
    FittedParameter p;
    p.key = options.free[static_cast<std::size_t>(k)];
    p.start = start[k];
    p.value = lsq.x[k];
    p.se = std::sqrt(lsq.covariance(k, k));
    p.determined =
        std::isfinite(p.se) &&
        std::find(lsq.undetermined.begin(), lsq.undetermined.end(), k) == lsq.undetermined.end();
    if (!p.determined) p.se = INFINITY;
    p.ci_low = p.determined ? p.value - t * p.se : -INFINITY;
    p.ci_high = p.determined ? p.value + t * p.se : INFINITY;
    if (!p.determined) undetermined.push_back(p.key);
    p.at_limit = std::find(lsq.at_limit.begin(), lsq.at_limit.end(), k) != lsq.at_limit.end();
    if (p.at_limit) {
      out.notes.push_back(
          p.key + " = " + fmt_g(p.value, 6) +
          " sits at the edge of the values the case accepts "
          "(a step of " +
          fmt_g(step[k], 3) +
          " beyond it is refused): the data push it to that "
          "limit, so the model's best is outside its range; the interval is from a one-sided "
          "difference and may reach past the limit");
    }
    out.parameters.push_back(p);
  }
  // The correlations, and the pairs the data cannot tell apart: |correlation| > 0.99.
  out.correlation.assign(static_cast<std::size_t>(n),
                         std::vector<double>(static_cast<std::size_t>(n), NAN));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto a = static_cast<std::size_t>(i);
    out.correlation[a][a] = out.parameters[a].determined ? 1.0 : NAN;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const auto b = static_cast<std::size_t>(j);
      const bool both = out.parameters[a].determined && out.parameters[b].determined;
      const double corr =
          lsq.covariance(i, j) / std::sqrt(lsq.covariance(i, i) * lsq.covariance(j, j));
      out.correlation[a][b] = out.correlation[b][a] = both && std::isfinite(corr) ? corr : NAN;
      if (std::isfinite(corr) && std::abs(corr) > 0.99) {
        out.notes.push_back(options.free[static_cast<std::size_t>(i)] + " and " +
                            options.free[static_cast<std::size_t>(j)] +
                            " are hardly separable by these data (correlation " + fmt_g(corr, 4) +
                            ")");
      }
    }
  }
  if (!undetermined.empty()) {
    std::string keys;
    bool through_A = true;  // all of them among the inputs of A (Eq. 7)
    for (const auto& k : undetermined) {
      keys += (keys.empty() ? "" : ", ") + k;
      through_A = through_A && (k == "segregation.neutral_mass" ||
                                k == "segregation.drag_coefficient" || k == "diffusion.b");
    }
    out.notes.push_back(
        "not separately determined by these data (J^T J singular, condition " +
        fmt_g(lsq.condition, 3) + "): " + keys +
        (through_A ? " (the steady f_L depends on m_N, c and b only through A, Eq. 7)"
                   : " (only a combination of them moves the fitted profiles)") +
        ": fit one of them with the others fixed; the other keys' intervals hold these at their "
        "fitted values");
  }
  const SolverResult best = solve_case(out.fitted);
  out.after = compare_profiles(prediction_of(best, out.fitted.flow.height), ref, options.range);
  out.A = summary_A(best);
  if (out.A) {
    // Delta method: var A = g^T C g with g = dA/dx by central differences.
    Eigen::VectorXd g(n);
    // The pseudo-inverse's covariance: the null directions (keys that enter only through A)
    // leave A unchanged, so A keeps an interval when they do not.
    bool ok = lsq.pseudo_covariance.size() == n * n && lsq.pseudo_covariance.allFinite();
    for (Eigen::Index k = 0; k < n && ok; ++k) {
      Eigen::VectorXd up = lsq.x, down = lsq.x;
      up[k] += step[k];
      down[k] -= step[k];
      try {
        const auto a_up = summary_A(solve_case(with(c, options.free, up)));
        const auto a_down = summary_A(solve_case(with(c, options.free, down)));
        ok = a_up && a_down;
        if (ok) g[k] = (*a_up - *a_down) / (2.0 * step[k]);
      } catch (const std::exception&) {
        ok = false;  // at a bound: no interval for A
      }
    }
    if (ok && g.norm() == 0.0) {
      ok = false;
      out.notes.push_back("A is not fitted: none of the free keys enters it (Eq. 7)");
    }
    if (ok) {
      const double se = std::sqrt(g.dot(lsq.pseudo_covariance * g));
      out.A_low = *out.A - t * se;
      out.A_high = *out.A + t * se;
    }
  }
  if (!out.converged) out.notes.push_back("the fit did not converge (" + out.status + ")");
  return out;
}

}  // namespace segrheo
