// NeutralMassFit: m_N and the drag coefficient c from intruders of several masses (Tripathi et al.
// 2021, Eq. 2 and Fig. 1(d); docs/theory.md, "DEM scene and protocol"). The force balance on a
// rising intruder, m_N g cos(theta) - m_L g cos(theta) - c pi eta d_L v_L = 0, makes
// x = eta d_L v_L linear in m_L:
//   x = a + beta m_L,  a = m_N g cos(theta) / (c pi),  beta = -g cos(theta) / (c pi)      (NM1)
//   m_N = -a / beta,   c = -g cos(theta) / (pi beta)                                      (NM2)
// The paper plots m_L against x; the fit here puts the measured quantity x (error sigma_x from
// the spread of the trajectories) on the left and the set mass m_L, which has no error, on the
// right, so that ordinary weighted least squares applies (weights 1 / sigma_x^2).
// Covariance of (a, beta): (X^T W X)^-1, scaled by the reduced chi^2 when that exceeds 1 (scatter
// beyond the stated errors widens the intervals, never narrows them). With no errors given
// (sigma_x = 0 everywhere) the fit is unweighted and the covariance is scaled by RSS / (n - 2)
// with Student-t quantiles of n - 2 degrees of freedom (two points without errors: no interval,
// both unbounded); with errors, normal quantiles, or Student-t ones when the reduced chi^2
// scaled the covariance (the scale is then itself an estimate).
// 95% intervals: m_N by Fieller's theorem (the set of m with (a + beta m)^2 <= q^2 var(a + beta
// m)), which stays correct when beta is poorly known (the delta method does not); c from the
// interval of beta, through (NM2), which is monotone on either side of 0.
#pragma once

#include <span>

namespace segrheo::dem {

struct NeutralMassPoint {
  double mass = 0.0;     // m_L, m_S
  double x = 0.0;        // eta d_L v_L, m_S g / d_S ... i.e. force / (pi c): units m_S g
  double sigma_x = 0.0;  // standard error of x
};

struct NeutralMassFit {
  double neutral_mass = 0.0, neutral_mass_low = 0.0, neutral_mass_high = 0.0;  // m_N, 95%
  double drag = 0.0, drag_low = 0.0, drag_high = 0.0;                          // c, 95%
  bool neutral_mass_bounded = true;  // false: beta is not significantly != 0, m_N unbounded
  bool drag_bounded = true;
  double intercept = 0.0, slope = 0.0;  // a, beta of (NM1)
  double var_intercept = 0.0, var_slope = 0.0, cov = 0.0;
  double chi2 = 0.0;      // weighted residual sum of squares
  int dof = 0;            // n - 2
  double quantile = 0.0;  // the q of the 95% intervals
  bool weighted = false;
};

// Throws std::invalid_argument for fewer than two points, fewer than two distinct masses, a
// negative or non-finite sigma, or a mix of zero and positive sigmas.
NeutralMassFit fit_neutral_mass(std::span<const NeutralMassPoint> points, double incline_radians,
                                double g = 1.0);

// The two-sided 95% quantile of Student's t with `dof` degrees of freedom (dof >= 1), from a table
// to 30 and the Cornish-Fisher series beyond (error < 1e-4 there).
double student_t_975(int dof);

}  // namespace segrheo::dem
