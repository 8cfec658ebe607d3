// RODAS3 (src/dae/rosenbrock_stepper.cpp): third order on a nonlinear problem with a known
// solution (fixed steps), L-stability (one huge step onto the equilibrium of a very stiff
// relaxation), the adaptive error control (the error follows rtol), conservation of a linear
// invariant to round-off, and the dense output's order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "segrheo/dae/rosenbrock_stepper.hpp"

namespace {

using segrheo::RosenbrockSettings;
using segrheo::RosenbrockStepper;

// y_i' = -y_i^3 on uncoupled components (a diagonal "tridiagonal" Jacobian):
// y_i = y0 / sqrt(1 + 2 y0^2 t).
struct Riccati {
  RosenbrockStepper::Rate rate = [](double, const double* y, std::vector<double>& f) {
    f.resize(2);
    for (int i = 0; i < 2; ++i) f[i] = -y[i] * y[i] * y[i];
  };
  RosenbrockStepper::RateAndJacobian both =
      [this](double t, const double* y, std::vector<double>& f, segrheo::RateJacobian& j) {
        rate(t, y, f);
        j.reset(2, false);
        j.diagonal = {-3.0 * y[0] * y[0], -3.0 * y[1] * y[1]};
      };
};

double riccati_error(double h) {
  Riccati p;
  RosenbrockSettings s;
  s.fixed_step = h;
  s.t_stop = 1.0;
  RosenbrockStepper r(p.rate, p.both, {1.0, 2.0}, s);
  while (r.step() != RosenbrockStepper::Outcome::stop) {
  }
  return std::max(std::abs(r.y()[0] - 1.0 / std::sqrt(3.0)), std::abs(r.y()[1] - 2.0 / 3.0));
}

TEST(Rodas3, ThirdOrderWithFixedSteps) {
  const double e1 = riccati_error(0.1), e2 = riccati_error(0.05), e3 = riccati_error(0.025);
  const double order = std::log(e2 / e3) / std::log(2.0);
  std::printf("  y' = -y^3, h = 0.1, 0.05, 0.025: errors %.3e %.3e %.3e, order %.2f\n", e1, e2, e3,
              order);
  EXPECT_NEAR(order, 3.0, 0.25);
}

// y' = -k (y - 1) with k = 1e8: an L-stable method lands on y = 1 in one step of h = 1, up to
// O(1 / (h k)) (an A-stable method that is not, such as ROS3P with R(inf) = -0.73, stays 0.73
// away).
TEST(Rodas3, LStableOnAVeryStiffRelaxation) {
  const double k = 1e8;
  RosenbrockStepper::Rate rate = [k](double, const double* y, std::vector<double>& f) {
    f = {-k * (y[0] - 1.0)};
  };
  RosenbrockStepper::RateAndJacobian both = [&](double t, const double* y, std::vector<double>& f,
                                                segrheo::RateJacobian& j) {
    rate(t, y, f);
    j.reset(1, false);
    j.diagonal = {-k};
  };
  RosenbrockSettings s;
  s.fixed_step = 1.0;
  s.t_stop = 1.0;
  RosenbrockStepper r(rate, both, {0.0}, s);
  (void)r.step();
  std::printf("  one step of h k = 1e8: y = 1 %+.2e\n", r.y()[0] - 1.0);
  EXPECT_NEAR(r.y()[0], 1.0, 10.0 / k);
}

// The discrete heat equation y' = A y (Neumann ends, so sum y is invariant): the adaptive run's
// error against the exact decay of its first mode follows rtol, and sum y stays to round-off.
TEST(Rodas3, ErrorFollowsTheToleranceAndTheInvariantIsKept) {
  const int n = 40;
  const double pi = 3.14159265358979323846;
  auto heat = [n](double, const double* y, std::vector<double>& f) {
    f.assign(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
      if (i > 0) f[i] += (y[i - 1] - y[i]) * n * n;
      if (i + 1 < n) f[i] += (y[i + 1] - y[i]) * n * n;
    }
  };
  RosenbrockStepper::RateAndJacobian both = [&](double t, const double* y, std::vector<double>& f,
                                                segrheo::RateJacobian& j) {
    heat(t, y, f);
    j.reset(static_cast<std::size_t>(n), false);
    j.lower.assign(static_cast<std::size_t>(n), 1.0 * n * n);
    j.upper.assign(static_cast<std::size_t>(n), 1.0 * n * n);
    j.diagonal.assign(static_cast<std::size_t>(n), -2.0 * n * n);
    j.diagonal.front() = j.diagonal.back() = -1.0 * n * n;
  };
  // The first cosine mode of the discrete operator: eigenvalue -4 n^2 sin^2(pi / (2 n)).
  std::vector<double> y0(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) y0[i] = 2.0 + std::cos(pi * (i + 0.5) / n);
  const double lambda = -4.0 * n * n * std::pow(std::sin(pi / (2.0 * n)), 2);
  std::vector<double> errors;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    RosenbrockSettings s;
    s.rtol = rtol;
    s.atol = 1e-12;
    s.t_stop = 0.5;
    RosenbrockStepper r(heat, both, y0, s);
    while (r.step() != RosenbrockStepper::Outcome::stop) {
    }
    double err = 0.0, sum = 0.0, sum0 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double exact = 2.0 + std::exp(lambda * 0.5) * std::cos(pi * (i + 0.5) / n);
      err = std::max(err, std::abs(r.y()[i] - exact));
      sum += r.y()[i];
      sum0 += y0[i];
    }
    std::printf("  heat, rtol %.0e: %ld steps, error %.2e, invariant %.1e\n", rtol,
                r.statistics().steps, err, std::abs(sum - sum0) / sum0);
    EXPECT_LT(std::abs(sum - sum0) / sum0, 1e-14);
    EXPECT_LT(err, 30.0 * rtol);  // of the order of the tolerance
    errors.push_back(err);
  }
  EXPECT_LT(errors[1], 0.1 * errors[0]);
  EXPECT_LT(errors[2], 0.1 * errors[1]);
}

// The cubic Hermite interpolant inside a step: local error O(h^4) on y' = -y^3.
TEST(Rodas3, DenseOutputIsThirdOrder) {
  std::vector<double> errors;
  for (double h : {0.04, 0.02}) {
    Riccati p;
    RosenbrockSettings s;
    s.fixed_step = h;
    s.t_stop = 1.0;
    RosenbrockStepper r(p.rate, p.both, {1.0, 2.0}, s);
    (void)r.step();
    const double t = 0.5 * h;
    const std::vector<double> y = r.interpolate(t);
    errors.push_back(std::abs(y[1] - 2.0 / std::sqrt(1.0 + 8.0 * t)));
  }
  const double order = std::log(errors[0] / errors[1]) / std::log(2.0);
  std::printf("  midpoint of the first step, h = 0.04, 0.02: %.2e %.2e (local order %.2f)\n",
              errors[0], errors[1], order);
  EXPECT_GT(order, 3.5);  // local error of a third-order interpolant: h^4
}

}  // namespace
