#include "segrheo/analytic/steady_concentration.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "segrheo/analytic/quadrature.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"

namespace segrheo {

namespace {
// k this close to -1 uses the double-pole form of the quadratic antiderivative.
constexpr double kDoublePoleWidth = 1e-9;
// k this close to 0 uses log1p(kf)/k -> f, which log1p keeps accurate; exact 0 is the linear form.

FractionPair from_logit(double z) {
  // f = 1/(1 + e^{-z}), 1 - f = 1/(1 + e^{z}), each without cancellation.
  return {1.0 / (1.0 + std::exp(-z)), 1.0 / (1.0 + std::exp(z))};
}
double logit(const FractionPair& p) { return std::log(p.f) - std::log(p.one_minus_f); }
}  // namespace

SteadyConcentration::SteadyConcentration(AlphaProfile::Kind kind, double k, double size_ratio,
                                         double a_parameter, double large_fraction)
    : kind_(kind),
      k_(kind == AlphaProfile::Kind::quadratic ? k : 0.0),
      r_(size_ratio),
      a_(a_parameter),
      f_t_(large_fraction) {
  if (!(a_ > 0.0) || !std::isfinite(a_))
    throw std::invalid_argument("SteadyConcentration: A = " + fmt_g(a_) + " must be > 0");
  if (!(r_ >= 1.0)) throw std::invalid_argument("SteadyConcentration: r must be >= 1");
  if (!(f_t_ > 0.0 && f_t_ < 1.0))
    throw std::invalid_argument("SteadyConcentration: f_T must lie in (0, 1)");
  if (kind_ == AlphaProfile::Kind::quadratic && k_ < -1.0)
    throw std::invalid_argument("SteadyConcentration: k must be >= -1");

  // mass_balance(f0) increases from 0 (f0 -> 0) to 1 (f0 -> 1) and exceeds f0: the root
  // lies below f_T. Bracket on x = ln f0, then bisect/secant (Illinois) to full precision.
  auto residual = [&](double x) { return mass_balance(std::exp(x)) - f_t_; };
  double x_hi = std::log(f_t_);
  double r_hi = residual(x_hi);
  double x_lo = x_hi;
  double r_lo = r_hi;
  const double x_min = std::log(1e-300);
  double step = 1.0;
  while (r_lo > 0.0) {
    x_hi = x_lo;
    r_hi = r_lo;
    x_lo = std::max(x_lo - step, x_min);
    r_lo = residual(x_lo);
    step *= 2.0;
    if (r_lo > 0.0 && x_lo <= x_min)
      throw SolverError("closed form: f_0L is below 1e-300 (A = " + fmt_g(a_) +
                        " is too strong a segregation for double precision)");
  }
  // Newton on [x_lo, x_hi] with r_lo <= 0 < r_hi, safeguarded by the bracket (Illinois false
  // position when a Newton step would leave it). The derivative comes free with the residual:
  // dM/df0 = 1 - w(f0) + H'(f0) / (A r^2) int w df, and w(f0) = 1, so
  // d(residual)/dx = f0 H'(f0) / (A r^2) (M(f0) - f0).
  int side = 0;
  double x = x_lo;
  double newton = std::numeric_limits<double>::quiet_NaN();
  for (int it = 0; it < 200; ++it) {
    x = (x_lo * r_hi - x_hi * r_lo) / (r_hi - r_lo);
    if (newton > x_lo && newton < x_hi) x = newton;
    if (!(x > x_lo && x < x_hi)) x = 0.5 * (x_lo + x_hi);
    const double f0 = std::exp(x);
    const double m = mass_balance(f0);
    const double rx = m - f_t_;
    if (rx == 0.0) break;
    const double slope = f0 * potential_slope({f0, 1.0 - f0}) / (a_ * r_ * r_) * (m - f0);
    newton = slope > 0.0 ? x - rx / slope : std::numeric_limits<double>::quiet_NaN();
    if (rx < 0.0) {
      x_lo = x;
      r_lo = rx;
      if (side == -1) r_hi *= 0.5;
      side = -1;
    } else {
      x_hi = x;
      r_hi = rx;
      if (side == +1) r_lo *= 0.5;
      side = +1;
    }
    if (x_hi - x_lo <= 1e-15 * (1.0 + std::abs(x)) ||
        std::abs(newton - x) <= 1e-15 * (1.0 + std::abs(x))) {
      if (newton > x_lo && newton < x_hi) x = newton;
      break;
    }
  }
  f0_ = std::exp(x);
  h0_ = potential({f0_, 1.0 - f0_});
}

double SteadyConcentration::potential(const FractionPair& p) const {
  const double f = p.f;
  const double q = p.one_minus_f;
  const double pm1 = r_ - 1.0;
  switch (kind_) {
    case AlphaProfile::Kind::constant:
      return std::log(f) + 2.0 * pm1 * f + 0.5 * pm1 * pm1 * f * f;
    case AlphaProfile::Kind::linear:
      return std::log(f) - r_ * r_ * std::log(q) - pm1 * pm1 * f;
    case AlphaProfile::Kind::quadratic: {
      if (std::abs(k_ + 1.0) < kDoublePoleWidth)
        return std::log(f) - (1.0 - pm1 * pm1) * std::log(q) + r_ * r_ / q;
      const double kp1 = k_ + 1.0;
      const double c = (kp1 - r_) * (kp1 - r_) / kp1;
      // log1p(k f)/k, with its k -> 0 limit f.
      const double l1p = (k_ == 0.0) ? f : std::log1p(k_ * f) / k_;
      return std::log(f) - r_ * r_ / kp1 * std::log(q) - c * l1p;
    }
  }
  return 0.0;
}

double SteadyConcentration::potential_slope(const FractionPair& p) const {
  const double d = 1.0 + (r_ - 1.0) * p.f;
  double g = 1.0;
  switch (kind_) {
    case AlphaProfile::Kind::constant:
      g = 1.0;
      break;
    case AlphaProfile::Kind::linear:
      g = p.one_minus_f;
      break;
    case AlphaProfile::Kind::quadratic:
      g = p.one_minus_f * (1.0 + k_ * p.f);
      break;
  }
  return d * d / (p.f * g);
}

double SteadyConcentration::integral_of_w(double f0, int power) const {
  const double h0 = potential({f0, 1.0 - f0});
  const double scale = static_cast<double>(power) / (a_ * r_ * r_);
  auto w_pow = [&](const FractionPair& p) { return std::exp(-(potential(p) - h0) * scale); };
  // Below f = 1/2 integrate in s = ln f (resolves the layer of width ~f0 near f0); above it in f,
  // where tanh-sinh takes the algebraic end behaviour (1 - f)^{1/(A(k+1))} in its stride.
  const double f_split = 0.5;
  double total = 0.0;
  double upper_start = f0;
  if (f0 < f_split) {
    const double s0 = std::log(f0);
    const double s1 = std::log(f_split);
    auto in_s = [&](double s, double, double) {
      const double f = std::exp(s);
      return w_pow({f, 1.0 - f}) * f;
    };
    total += tanh_sinh(in_s, s0, s1).value;
    upper_start = f_split;
  }
  auto in_f = [&](double f, double, double to_one) { return w_pow({f, to_one}); };
  total += tanh_sinh(in_f, upper_start, 1.0).value;
  return total;
}

double SteadyConcentration::mass_balance(double f0) const { return f0 + integral_of_w(f0, 1); }

double SteadyConcentration::large_centre_of_mass() const {
  // int_0^1 xi f dxi = 1/2 - (1/2) int_{f0}^1 Y^2 df with Y = 1 - w (integration by parts).
  const double int_w = integral_of_w(f0_, 1);
  const double int_w2 = integral_of_w(f0_, 2);
  const double int_y2 = (1.0 - f0_) - 2.0 * int_w + int_w2;
  return 0.5 * (1.0 - int_y2) / f_t_;
}

double SteadyConcentration::height_fraction(double f) const {
  if (f <= f0_) return 0.0;
  if (f >= 1.0) {
    if (kind_ != AlphaProfile::Kind::constant) return 1.0;
  }
  const double q = f >= 1.0 ? 0.0 : 1.0 - f;
  return -std::expm1(-(potential({f, q}) - h0_) / (a_ * r_ * r_));
}

FractionPair SteadyConcentration::fraction_at(double xi) const {
  if (xi <= 0.0) return {f0_, 1.0 - f0_};
  if (xi >= 1.0) return {1.0, 0.0};
  // Solve H(f) - H(f0) = T with T = -A r^2 ln(1 - xi), monotone in f.
  const double target = h0_ - a_ * r_ * r_ * std::log1p(-xi);
  if (kind_ == AlphaProfile::Kind::constant && potential({1.0, 0.0}) <= target) return {1.0, 0.0};
  auto phi = [&](double z) { return potential(from_logit(z)) - target; };
  double z_lo = logit({f0_, 1.0 - f0_});
  double z_hi = std::max(z_lo, 0.0) + 1.0;
  while (phi(z_hi) < 0.0) {
    z_lo = z_hi;
    z_hi = 2.0 * z_hi + 1.0;
    if (z_hi > 1e4) return {1.0, 0.0};  // 1 - f below e^-10000: f is 1 in double
  }
  double z = 0.5 * (z_lo + z_hi);
  for (int it = 0; it < 200; ++it) {
    const FractionPair p = from_logit(z);
    const double value = potential(p) - target;
    if (value < 0.0)
      z_lo = z;
    else
      z_hi = z;
    // dH/dz = dH/df f (1 - f)
    const double slope = potential_slope(p) * p.f * p.one_minus_f;
    double next = z - value / slope;
    if (!(next > z_lo && next < z_hi)) next = 0.5 * (z_lo + z_hi);
    if (std::abs(next - z) <= 4.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(z)) ||
        z_hi - z_lo <= 4.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(z))) {
      z = next;
      break;
    }
    z = next;
  }
  return from_logit(z);
}

}  // namespace segrheo
