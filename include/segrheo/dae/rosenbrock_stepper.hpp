// RosenbrockStepper: the L-stable, stiffly accurate Rosenbrock method RODAS3 (Sandu, Verwer, Blom,
// Spee, Carmichael & Potra, Atmos. Environ. 31, 3459 (1997); 4 stages, order 3, embedded order 2)
// for an ODE y' = F(t, y) with a tridiagonal Jacobian (plus, with a density difference, a strictly
// upper part of rank one: rate_jacobian.hpp) given exactly, as the quasi-steady segregation problem
// has (docs/theory.md, "Transient problem", time stepping). In the form of
// Hairer & Wanner (1996, IV.7), with M = I/(h gamma) - J factored once per step,
//   M u_i = F(t, y + sum_j a_ij u_j) + sum_j (c_ij / h) u_j,   y_new = y + sum_i m_i u_i,
// and the error estimate u_4. One pass over the faces per step gives F and J at the new state
// (the next step's first stage, the steady test, the dense output); two more F per step. The
// method conserves every linear invariant of F (the mass of large grains) to round-off, since
// w^T J = 0 makes w^T u_i = 0. No per-step overhead beyond that: for 100 cells a step costs what
// its four face passes cost.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "segrheo/dae/rate_jacobian.hpp"

namespace segrheo {

struct RosenbrockSettings {
  double rtol = 1e-4;
  double atol = 1e-10;
  // Components that are fractions in [0, 1]: error weight 1 / (rtol min(|y|, |1 - y|) + atol), as
  // IdaSettings::fraction_components.
  std::vector<bool> fraction_components;
  long max_steps = 200000;
  double t_stop = 1e7;
  double fixed_step = 0.0;  // > 0: steps of this size without error control (convergence tests)
};

struct RosenbrockStatistics {
  long steps = 0;     // accepted
  long rejected = 0;  // by the error test or a non-finite stage
  long rate_evaluations = 0;
  long jacobian_evaluations = 0;  // each with a rate evaluation
  double last_step = 0.0;
};

class RosenbrockStepper {
 public:
  // F and its Jacobian in one call; `rate` alone when the Jacobian is not wanted.
  using RateAndJacobian = std::function<void(double t, const double* y, std::vector<double>& rate,
                                             RateJacobian& jacobian)>;
  using Rate = std::function<void(double t, const double* y, std::vector<double>& rate)>;

  RosenbrockStepper(Rate rate, RateAndJacobian rate_and_jacobian, std::vector<double> y0,
                    RosenbrockSettings settings);

  enum class Outcome { step, stop };
  // One accepted step (rejected tries repeat it with a smaller h), not past t_stop. Throws
  // SolverError when the step size collapses or max_steps is reached.
  Outcome step();

  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] const std::vector<double>& y() const { return y_; }
  [[nodiscard]] const std::vector<double>& yp() const { return f_; }  // F(t, y)
  [[nodiscard]] double previous_time() const { return t_previous_; }
  // y at a time inside the last step: the cubic Hermite interpolant of y and F at its two ends
  // (third order, as the method).
  [[nodiscard]] std::vector<double> interpolate(double t) const;
  [[nodiscard]] const RosenbrockStatistics& statistics() const { return stats_; }

 private:
  [[nodiscard]] double error_norm(const std::vector<double>& error) const;
  void clamp_round_off(std::vector<double>& y) const;

  Rate rate_;
  RateAndJacobian rate_and_jacobian_;
  RosenbrockSettings settings_;
  std::vector<double> y_, f_;  // state and F at t_
  RateJacobian jacobian_;      // J at t_
  std::vector<double> y_previous_, f_previous_;
  struct Scratch {  // a step's stages, kept to spare the allocations
    std::vector<double> u1, u2, u3, u4, stage, f_stage, y_next, f_next;
    RateJacobian jacobian_next;
  } scratch_;
  double t_ = 0.0, t_previous_ = 0.0, h_ = 0.0;
  RosenbrockStatistics stats_;
};

}  // namespace segrheo
