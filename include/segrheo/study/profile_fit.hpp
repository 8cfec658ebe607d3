// Least-squares fit of case parameters to reference profiles: the free parameters (dotted case
// keys, study/case_parameters.hpp) minimise
//   sum over bins of (f_pred - f_ref)^2  [+ sum of ((u_pred - u_ref) / max |u_ref|)^2]      (PF1)
// over the bins of profile_comparison.hpp's range, by Levenberg-Marquardt
// (study/least_squares.hpp), each solve the case's own solver. 95% intervals are linearised:
// value +- t_{0.975, m - n} sqrt(C_jj), C = s^2 (J^T J)^-1. The derived A of Eq. 7 and its
// interval (delta method) are reported too: the steady f_L depends on m_N, c and b only through
// A (docs/theory.md, "Steady concentration"), so a fit that frees more than one of them cannot
// tell them apart, which the fit reports instead of inventing intervals.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "segrheo/model/case.hpp"
#include "segrheo/study/profile_comparison.hpp"

namespace segrheo {

struct FitOptions {
  std::vector<std::string> free;  // dotted keys
  bool on_u = false;              // include u in (PF1)
  ComparisonOptions range;
};

struct FittedParameter {
  std::string key;
  double start = 0.0, value = 0.0, se = 0.0, ci_low = 0.0, ci_high = 0.0;
  bool determined = true;  // false: its interval is not finite (see notes)
  bool at_limit = false;   // at the edge of the values the case accepts (see notes)
};

struct ProfileFit {
  std::vector<FittedParameter> parameters;
  Case fitted;
  ProfileComparison before, after;
  // C_ij / sqrt(C_ii C_jj) of the free keys, in their order; NaN in the row and column of a key
  // that is not determined. Near +-1: the data move the two keys only together.
  std::vector<std::vector<double>> correlation;
  std::optional<double> A, A_low, A_high;  // Eq. 7's A at the fit and its 95% interval
  bool converged = false;
  double condition = 0.0;  // of the scaled J^T J
  std::string status;
  int points = 0;
  std::vector<std::string> notes;
};

// Throws std::invalid_argument for an unknown key or no free parameter, ConfigError for a bad
// range, SolverError when the case cannot be solved at its starting values.
ProfileFit fit_case(const Case& c, const ReferenceProfile& reference, const FitOptions& options);

}  // namespace segrheo
