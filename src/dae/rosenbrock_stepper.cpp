#include "segrheo/dae/rosenbrock_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"

namespace segrheo {

namespace {

// RODAS3 (Sandu et al. 1997, the KPP library's "RODAS-3"): gamma, the stage couplings a_ij and
// c_ij, the weights m_i; the error estimate is the last stage, u_4. Stage 2 sits at y (a_21 = 0),
// so it reuses F(t, y); stages 3 and 4 are at t + h.
constexpr double kGamma = 0.5;
constexpr double kC21 = 4.0, kC31 = 1.0, kC32 = -1.0, kC41 = 1.0, kC42 = -1.0, kC43 = -8.0 / 3.0;
constexpr double kOrderOfError = 3.0;  // the step controller's exponent is 1 / 3
constexpr double kRoundOff = 1e-12;

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

RosenbrockStepper::RosenbrockStepper(Rate rate, RateAndJacobian rate_and_jacobian,
                                     std::vector<double> y0, RosenbrockSettings settings)
    : rate_(std::move(rate)),
      rate_and_jacobian_(std::move(rate_and_jacobian)),
      settings_(std::move(settings)),
      y_(std::move(y0)) {
  if (settings_.fraction_components.empty()) settings_.fraction_components.assign(y_.size(), false);
  rate_and_jacobian_(0.0, y_.data(), f_, jacobian_);
  ++stats_.jacobian_evaluations;
  if (!finite(f_)) throw SolverError("the rate is not finite at the initial state");
  // First step from the sizes of y and F in the error norm (Hairer, Norsett & Wanner, II.4).
  const double d0 = error_norm(y_), d1 = error_norm(f_);
  h_ = (d0 > 1e-5 && d1 > 1e-5) ? 0.01 * d0 / d1 : 1e-6;
  h_ = std::clamp(h_, 1e-10, std::max(1e-10, settings_.t_stop));
  if (settings_.fixed_step > 0.0) h_ = settings_.fixed_step;
  y_previous_ = y_;
  f_previous_ = f_;
}

void RosenbrockStepper::clamp_round_off(std::vector<double>& y) const {
  // A fraction a round-off past 0 or 1 (the stage sums of a full or an empty cell, the basis sums
  // of the interpolant) goes back; a real excursion stays, for f_min and f_max to show.
  for (std::size_t i = 0; i < y.size(); ++i)
    if (settings_.fraction_components[i] && y[i] - 1.0 < kRoundOff && -y[i] < kRoundOff)
      y[i] = std::clamp(y[i], 0.0, 1.0);
}

double RosenbrockStepper::error_norm(const std::vector<double>& error) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < y_.size(); ++i) {
    const double size = settings_.fraction_components[i]
                            ? std::min(std::abs(y_[i]), std::abs(1.0 - y_[i]))
                            : std::abs(y_[i]);
    const double e = error[i] / (settings_.rtol * size + settings_.atol);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(y_.size()));
}

RosenbrockStepper::Outcome RosenbrockStepper::step() {
  if (stats_.steps >= settings_.max_steps)
    throw SolverError("stopped after solver.max_steps = " + std::to_string(settings_.max_steps) +
                      " steps at t = " + fmt_g(t_));
  const std::size_t n = y_.size();
  auto& [u1, u2, u3, u4, stage, f_stage, y_next, f_next, jacobian_next] = scratch_;
  for (auto* v : {&u1, &u2, &u3, &u4, &stage, &f_stage, &y_next}) v->resize(n);
  bool rejected_before = false;
  for (;;) {
    const double h = std::min(h_, settings_.t_stop - t_);
    // M = I/(h gamma) - J, factored once for the four stages.
    const ShiftedJacobianFactor m(1.0 / (h * kGamma), jacobian_);
    u1 = f_;
    m.solve(u1);
    const double inv_h = 1.0 / h;
    for (std::size_t i = 0; i < n; ++i) u2[i] = f_[i] + kC21 * inv_h * u1[i];
    m.solve(u2);
    for (std::size_t i = 0; i < n; ++i) stage[i] = y_[i] + 2.0 * u1[i];
    rate_(t_ + h, stage.data(), f_stage);
    for (std::size_t i = 0; i < n; ++i) u3[i] = f_stage[i] + (kC31 * u1[i] + kC32 * u2[i]) * inv_h;
    m.solve(u3);
    for (std::size_t i = 0; i < n; ++i) stage[i] = y_[i] + 2.0 * u1[i] + u3[i];
    rate_(t_ + h, stage.data(), f_stage);
    for (std::size_t i = 0; i < n; ++i)
      u4[i] = f_stage[i] + (kC41 * u1[i] + kC42 * u2[i] + kC43 * u3[i]) * inv_h;
    m.solve(u4);
    stats_.rate_evaluations += 2;
    double error = error_norm(u4);
    for (std::size_t i = 0; i < n; ++i) y_next[i] = stage[i] + u4[i];  // stiffly accurate
    clamp_round_off(y_next);
    if (settings_.fixed_step > 0.0 && std::isfinite(error)) error = 0.5;  // no error control
    if (std::isfinite(error) && error <= 1.0 && finite(y_next)) {
      rate_and_jacobian_(t_ + h, y_next.data(), f_next, jacobian_next);
      ++stats_.jacobian_evaluations;
      if (!finite(f_next)) error = 4.0;  // retry shorter: the closures fail there
    } else if (!std::isfinite(error) || !finite(y_next)) {
      error = 1e6;
    }
    if (error <= 1.0) {
      y_previous_.swap(y_);
      f_previous_.swap(f_);
      y_.swap(y_next);
      f_.swap(f_next);
      std::swap(jacobian_, jacobian_next);
      t_previous_ = t_;
      t_ = (h == settings_.t_stop - t_) ? settings_.t_stop : t_ + h;
      ++stats_.steps;
      stats_.last_step = h;
      const double grow = error > 0.0 ? 0.9 * std::pow(error, -1.0 / kOrderOfError) : 6.0;
      h_ = settings_.fixed_step > 0.0 ? settings_.fixed_step
                                      : h * std::clamp(grow, 0.2, rejected_before ? 1.0 : 6.0);
      return t_ >= settings_.t_stop ? Outcome::stop : Outcome::step;
    }
    ++stats_.rejected;
    rejected_before = true;
    h_ = h * std::clamp(0.9 * std::pow(error, -1.0 / kOrderOfError), 0.1, 0.5);
    if (h_ < 1e-14 * std::max(1.0, t_))
      throw SolverError("the time step fell to " + fmt_g(h_) + " at t = " + fmt_g(t_) +
                        " (a non-finite rate or an error test that cannot be met): try more cells "
                        "or the default scheme (sg_logmean)");
  }
}

std::vector<double> RosenbrockStepper::interpolate(double t) const {
  const double h = t_ - t_previous_;
  if (!(h > 0.0)) return y_;
  const double s = std::clamp((t - t_previous_) / h, 0.0, 1.0);
  // Cubic Hermite basis on [0, 1].
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  std::vector<double> out(y_.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = h00 * y_previous_[i] + h10 * h * f_previous_[i] + h01 * y_[i] + h11 * h * f_[i];
  clamp_round_off(out);
  return out;
}

}  // namespace segrheo
