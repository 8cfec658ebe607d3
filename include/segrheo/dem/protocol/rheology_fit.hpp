// RheologyFit: the mu(I) and phi(I) laws of the continuum model (MixtureMuI; Jop, Forterre &
// Pouliquen, Nature 441, 727 (2006); da Cruz et al., PRE 72, 021309 (2005)) fitted to the
// (I, mu, phi) of DEM chute flows at several inclines (docs/theory.md, "Parameters and what the
// calibration delivers"):
//   mu(I)  = mu_s + (mu_2 - mu_s) / (1 + I_0 / I)                                         (RF1)
//   phi(I) = phi_max - a I                                                                (RF2)
// (RF1) by Levenberg-Marquardt on the three parameters (unweighted least squares in mu), started
// from mu_s = min mu, mu_2 = max mu + 0.1, I_0 = the median I; (RF2) by ordinary least squares.
// Standard errors from s^2 (J^T J)^-1, s^2 = RSS / (n - p). In steady chute flow mu = tan(theta)
// through the bulk (the momentum balance), so one incline gives one mu and a narrow band of I:
// (RF1) needs at least three inclines that give distinct I.
#pragma once

#include <span>

namespace segrheo::dem {

struct RheologyPoint {
  double inertial_number = 0.0;
  double friction = 0.0;  // mu = tau / P
  double packing_fraction = 0.0;
};

struct RheologyFit {
  double mu_s = 0.0, mu_2 = 0.0, inertial_scale = 0.0;  // I_0
  double mu_s_error = 0.0, mu_2_error = 0.0, inertial_scale_error = 0.0;
  double mu_rms = 0.0;  // rms residual of (RF1)
  double phi_max = 0.0, phi_slope = 0.0, phi_max_error = 0.0, phi_slope_error = 0.0;
  double phi_rms = 0.0;
  int iterations = 0;
  // Levenberg-Marquardt reached a minimum within its 200 iterations. Scattered points (a short
  // run in a small box) can send it down a valley where I_0 -> 0 and mu_s is free; then the
  // parameters are where it stopped, their errors infinite, and the law not determined.
  bool friction_converged = false;
  // (RF1) is determined by the data: mu_2 > mu_s, I_0 below 10 times the largest I measured, and
  // each of mu_s, mu_2, I_0 known to better than its own size (mu_2 - mu_s for mu_2). Points on
  // a straight line in I, for instance, drive I_0 and mu_2 to infinity together: not determined.
  bool friction_determined = false;
};

// Throws std::invalid_argument for fewer than four points or non-positive I. Points that (RF1)
// cannot fit are not an error: friction_converged and friction_determined say so, and (RF2) is
// fitted all the same.
RheologyFit fit_rheology(std::span<const RheologyPoint> points);

}  // namespace segrheo::dem
