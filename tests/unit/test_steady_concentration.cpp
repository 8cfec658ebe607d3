// The closed-form steady concentration (Eq. 7 and its constant/linear variants) against
// - the check values of docs/theory.md, "Steady concentration",
// - an independent numerical integration of Eq. 6 (adaptive Runge-Kutta in y, from the raw
//   parameters alpha0, c, b, phi, theta rather than the lumped A),
// - the mass balance (by an independent quadrature over y of the inverted profile),
// - the k -> 0 limit (the linear form),
// over f_T from 0.01 to 0.99 and f_0L down to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "segrheo/analytic/quadrature.hpp"
#include "segrheo/analytic/steady_concentration.hpp"

using segrheo::AlphaProfile;
using segrheo::SteadyConcentration;

namespace {

// ---------------------------------------------------------------- check values
struct CheckValue {
  double r, k, a, f_t, f0;
};

class CheckValues : public ::testing::TestWithParam<CheckValue> {};

TEST_P(CheckValues, BaseFractionMatchesPublishedDecimals) {
  const auto cv = GetParam();
  const SteadyConcentration sc(AlphaProfile::Kind::quadratic, cv.k, cv.r, cv.a, cv.f_t);
  // The check values are given to 5 decimals: agree to half a unit in the last.
  EXPECT_NEAR(sc.base_fraction(), cv.f0, 0.5e-5);
  EXPECT_NEAR(sc.mean_fraction(), cv.f_t, 1e-13);
}

// docs/theory.md, "Steady concentration" (derived, two independent implementations).
INSTANTIATE_TEST_SUITE_P(Physics, CheckValues,
                         ::testing::Values(CheckValue{1.5, 1.5, 1.0, 0.5, 0.11751},
                                           CheckValue{1.5, 1.5, 2.0, 0.5, 0.02679},
                                           CheckValue{2.0, 2.0, 1.0, 0.5, 0.05070}));

// The root is located to 1e-10 relative: the mass balance changes sign across f0 (1 -+ 1e-10).
TEST(SteadyConcentration, BaseFractionBracketedToTenDigits) {
  for (const auto& cv : {CheckValue{1.5, 1.5, 1.0, 0.5, 0}, CheckValue{1.5, 1.5, 2.0, 0.5, 0},
                         CheckValue{2.0, 2.0, 1.0, 0.5, 0}, CheckValue{2.0, 2.0, 8.0, 0.2, 0}}) {
    const SteadyConcentration sc(AlphaProfile::Kind::quadratic, cv.k, cv.r, cv.a, cv.f_t);
    const double f0 = sc.base_fraction();
    EXPECT_LT(sc.mass_balance(f0 * (1.0 - 1e-10)), cv.f_t) << "A = " << cv.a;
    EXPECT_GT(sc.mass_balance(f0 * (1.0 + 1e-10)), cv.f_t) << "A = " << cv.a;
  }
}

// ---------------------------------------------------------------- Eq. 6 by Runge-Kutta
// Eq. 6 of the paper with D = b d_mix^2 gammadot (gammadot cancels), for equal-density grains
// (m_L = r^3, d_L = r, rho_p = 6/pi):
//   df/dy = alpha(f) m_L cot(theta) f / (c pi phi rho_p (h - y) d_L b d_mix^2).
struct RawParameters {
  double r, k, m_n, c, b, phi, theta_deg, h;
  AlphaProfile::Kind kind;
  [[nodiscard]] double alpha0() const { return m_n / (r * r * r) - 1.0; }
  [[nodiscard]] double a_parameter() const {
    const double theta = theta_deg * std::numbers::pi / 180.0;
    return alpha0() / std::tan(theta) / (6.0 * b * c * phi);
  }
};

double eq6_rhs(const RawParameters& p, double y, double f) {
  const double theta = p.theta_deg * std::numbers::pi / 180.0;
  const AlphaProfile alpha(p.kind, p.alpha0(), p.k);
  const double d_mix = 1.0 + (p.r - 1.0) * f;
  const double rho_p = 6.0 / std::numbers::pi;
  return alpha(f).value * p.r * p.r * p.r / std::tan(theta) * f /
         (p.c * std::numbers::pi * p.phi * rho_p * (p.h - y) * p.r * p.b * d_mix * d_mix);
}

// Dormand-Prince 5(4) with step control; returns f at each of ys (ascending).
std::vector<double> integrate_eq6(const RawParameters& p, double f0, const std::vector<double>& ys,
                                  double tol) {
  static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static const double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45,
                      a42 = -56.0 / 15, a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187,
                      a53 = 64448.0 / 6561, a54 = -212.0 / 729, a61 = 9017.0 / 3168,
                      a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                      a65 = -5103.0 / 18656;
  static const double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                      b6 = 11.0 / 84;
  static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                      e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
  auto rhs = [&](double y, double f) { return eq6_rhs(p, y, f); };
  std::vector<double> out;
  double y = 0.0, f = f0, step = 1e-3;
  for (double target : ys) {
    while (y < target) {
      step = std::min(step, target - y);
      const double k1 = rhs(y, f);
      const double k2 = rhs(y + c2 * step, f + step * a21 * k1);
      const double k3 = rhs(y + c3 * step, f + step * (a31 * k1 + a32 * k2));
      const double k4 = rhs(y + c4 * step, f + step * (a41 * k1 + a42 * k2 + a43 * k3));
      const double k5 = rhs(y + c5 * step, f + step * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
      const double k6 =
          rhs(y + step, f + step * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
      const double f_new = f + step * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
      const double k7 = rhs(y + step, f_new);
      const double err =
          std::abs(step * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7));
      const double scale = tol * (std::abs(f_new) + 1e-300);
      if (err <= scale) {
        y += step;
        f = f_new;
      }
      step *= std::clamp(0.9 * std::pow(scale / (err + 1e-300), 0.2), 0.2, 5.0);
    }
    out.push_back(f);
  }
  return out;
}

class AgainstEq6 : public ::testing::TestWithParam<RawParameters> {};

TEST_P(AgainstEq6, ProfileMatchesNumericalIntegration) {
  const RawParameters p = GetParam();
  for (double f_t : {0.2, 0.5, 0.8}) {
    const SteadyConcentration sc(p.kind, p.k, p.r, p.a_parameter(), f_t);
    std::vector<double> ys;
    for (int i = 1; i <= 60; ++i) ys.push_back(p.h * 0.995 * i / 60.0);
    const auto f_ode = integrate_eq6(p, sc.base_fraction(), ys, 1e-12);
    double worst = 0.0;
    for (std::size_t i = 0; i < ys.size(); ++i) {
      const double f_cf = sc.fraction_at(ys[i] / p.h).f;
      if (f_cf >= 1.0) break;  // constant alpha: pure-large cap above y_1
      worst = std::max(worst, std::abs(f_cf - f_ode[i]));
    }
    EXPECT_LT(worst, 1e-9) << "f_T = " << f_t;
  }
}

INSTANTIATE_TEST_SUITE_P(Figures, AgainstEq6,
                         ::testing::Values(RawParameters{1.5, 1.5, 4.85, 3.0, 0.042, 0.5587, 25.0,
                                                         25.0, AlphaProfile::Kind::quadratic},
                                           RawParameters{1.5, 1.5, 4.85, 3.0, 0.042, 0.5587, 25.0,
                                                         25.0, AlphaProfile::Kind::linear},
                                           RawParameters{1.5, 1.5, 4.85, 3.0, 0.042, 0.5587, 25.0,
                                                         25.0, AlphaProfile::Kind::constant},
                                           RawParameters{2.0, 2.0, 11.57, 3.0, 0.042, 0.5587, 25.0,
                                                         25.0, AlphaProfile::Kind::quadratic},
                                           RawParameters{1.5, 1.5, 4.85, 3.0, 0.042, 0.57, 23.0,
                                                         20.0, AlphaProfile::Kind::quadratic},
                                           RawParameters{2.0, -0.5, 11.57, 1.0, 0.1, 0.55, 29.0,
                                                         30.0, AlphaProfile::Kind::quadratic}));

// ---------------------------------------------------------------- mass balance, robustness
// Depth average of f(y) by tanh-sinh over xi = y/h of the inverted profile: a route independent
// of the integration by parts the solver uses.
// Constant alpha has a kink where f reaches 1 (xi_1 < 1); the pure-large cap above it is exact.
double depth_average(const SteadyConcentration& sc) {
  auto f_of_xi = [&](double xi, double, double) { return sc.fraction_at(xi).f; };
  const double xi_1 = sc.height_fraction(1.0);
  return segrheo::tanh_sinh(f_of_xi, 0.0, xi_1, 1e-13).value + (1.0 - xi_1);
}

TEST(SteadyConcentration, MassBalanceAcrossCompositionsAndStrengths) {
  for (auto kind :
       {AlphaProfile::Kind::quadratic, AlphaProfile::Kind::linear, AlphaProfile::Kind::constant}) {
    for (double f_t : {0.01, 0.05, 0.2, 0.5, 0.8, 0.95, 0.99}) {
      for (double a : {0.05, 0.3, 1.0, 3.0, 10.0}) {
        const SteadyConcentration sc(kind, 1.5, 1.5, a, f_t);
        const double f0 = sc.base_fraction();
        ASSERT_GT(f0, 0.0);
        ASSERT_LT(f0, f_t);
        EXPECT_NEAR(sc.mean_fraction(), f_t, 1e-12 * f_t) << "A = " << a << " f_T = " << f_t;
        EXPECT_NEAR(depth_average(sc), f_t, 1e-8)
            << "kind " << static_cast<int>(kind) << " A = " << a << " f_T = " << f_t;
      }
    }
  }
}

TEST(SteadyConcentration, TinyBaseFractionsStayAccurate) {
  // Strong segregation: f_0L far below 1e-12 and the profile still conserves mass.
  for (double a : {20.0, 40.0, 80.0}) {
    const SteadyConcentration sc(AlphaProfile::Kind::quadratic, 1.5, 1.5, a, 0.5);
    EXPECT_LT(sc.base_fraction(), a >= 40.0 ? 1e-12 : 1e-5);
    EXPECT_GT(sc.base_fraction(), 0.0);
    EXPECT_NEAR(sc.mean_fraction(), 0.5, 1e-12);
    EXPECT_NEAR(depth_average(sc), 0.5, 1e-8) << "A = " << a;
    EXPECT_LT(sc.mass_balance(sc.base_fraction() * (1.0 - 1e-10)), 0.5);
    EXPECT_GT(sc.mass_balance(sc.base_fraction() * (1.0 + 1e-10)), 0.5);
  }
}

TEST(SteadyConcentration, ProfileIsMonotoneBoundedAndReachesOneAtSurface) {
  for (auto kind :
       {AlphaProfile::Kind::quadratic, AlphaProfile::Kind::linear, AlphaProfile::Kind::constant}) {
    const SteadyConcentration sc(kind, 1.5, 1.5, 2.0, 0.5);
    double previous = 0.0;
    for (int i = 0; i <= 1000; ++i) {
      const auto p = sc.fraction_at(i / 1000.0);
      EXPECT_GE(p.f, previous);
      EXPECT_GE(p.f, 0.0);
      EXPECT_LE(p.f, 1.0);
      EXPECT_NEAR(p.f + p.one_minus_f, 1.0, 1e-15);
      previous = p.f;
    }
    EXPECT_EQ(sc.fraction_at(1.0).f, 1.0);
    EXPECT_DOUBLE_EQ(sc.fraction_at(0.0).f, sc.base_fraction());
  }
}

TEST(SteadyConcentration, InversionIsConsistentWithExplicitHeight) {
  const SteadyConcentration sc(AlphaProfile::Kind::quadratic, 2.0, 2.0, 1.0, 0.5);
  for (double xi : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999, 1.0 - 1e-9}) {
    const double f = sc.fraction_at(xi).f;
    EXPECT_NEAR(sc.height_fraction(f), xi, 1e-12 * std::max(1.0, 1.0 / (1.0 - xi)));
  }
}

// Near the surface 1 - f ~ (1 - y/h)^{A(k+1)} (docs/theory.md, "Steady concentration").
TEST(SteadyConcentration, SurfaceExponent) {
  const double a = 0.7, k = 1.5;
  const SteadyConcentration sc(AlphaProfile::Kind::quadratic, k, 1.5, a, 0.5);
  const double q1 = sc.fraction_at(1.0 - 1e-6).one_minus_f;
  const double q2 = sc.fraction_at(1.0 - 1e-8).one_minus_f;
  EXPECT_NEAR(std::log(q1 / q2) / std::log(100.0), a * (k + 1.0), 1e-5);
}

// ---------------------------------------------------------------- k -> 0 limit
TEST(SteadyConcentration, SmallKApproachesLinearForm) {
  for (double f_t : {0.2, 0.5, 0.8}) {
    const SteadyConcentration linear(AlphaProfile::Kind::linear, 0.0, 1.5, 1.3, f_t);
    const SteadyConcentration k_zero(AlphaProfile::Kind::quadratic, 0.0, 1.5, 1.3, f_t);
    EXPECT_NEAR(k_zero.base_fraction(), linear.base_fraction(), 1e-13);
    double previous_gap = 1.0;
    for (double k : {1e-2, 1e-4, 1e-6}) {
      const SteadyConcentration quad(AlphaProfile::Kind::quadratic, k, 1.5, 1.3, f_t);
      const double gap = std::abs(quad.base_fraction() - linear.base_fraction());
      EXPECT_LT(gap, 10.0 * k * linear.base_fraction());  // O(k) convergence
      EXPECT_LT(gap, previous_gap);
      previous_gap = gap;
      for (double xi : {0.1, 0.5, 0.9})
        EXPECT_NEAR(quad.fraction_at(xi).f, linear.fraction_at(xi).f, 10.0 * k);
    }
  }
}

TEST(SteadyConcentration, DoublePoleFormIsContinuousAtKMinusOne) {
  const SteadyConcentration at(AlphaProfile::Kind::quadratic, -1.0, 2.0, 1.0, 0.5);
  const SteadyConcentration near(AlphaProfile::Kind::quadratic, -1.0 + 1e-5, 2.0, 1.0, 0.5);
  EXPECT_NEAR(at.base_fraction(), near.base_fraction(), 1e-4 * at.base_fraction());
  EXPECT_NEAR(at.mean_fraction(), 0.5, 1e-12);
}

TEST(SteadyConcentration, RejectsParametersOutsideTheModel) {
  EXPECT_THROW(SteadyConcentration(AlphaProfile::Kind::quadratic, 1.5, 1.5, 0.0, 0.5),
               std::invalid_argument);
  EXPECT_THROW(SteadyConcentration(AlphaProfile::Kind::quadratic, 1.5, 1.5, 1.0, 1.0),
               std::invalid_argument);
  EXPECT_THROW(SteadyConcentration(AlphaProfile::Kind::quadratic, -1.5, 1.5, 1.0, 0.5),
               std::invalid_argument);
  EXPECT_THROW(SteadyConcentration(AlphaProfile::Kind::quadratic, 1.5, 0.9, 1.0, 0.5),
               std::invalid_argument);
}

}  // namespace
