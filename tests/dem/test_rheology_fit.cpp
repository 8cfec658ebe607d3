// The mu(I), phi(I) fit of several inclines (issue 4 item 4): exact points give back the law,
// noisy points give it back within a few standard errors, and too few points are refused.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "segrheo/dem/rheology_fit.hpp"

namespace segrheo::dem {
namespace {

// Jop et al. (2006), glass beads: mu_s = 0.382, mu_2 = 0.643, I_0 = 0.279; da Cruz et al.:
// phi_max = 0.60, a = 0.31.
double mu_law(double i) { return 0.382 + (0.643 - 0.382) / (1.0 + 0.279 / i); }
double phi_law(double i) { return 0.60 - 0.31 * i; }

TEST(RheologyFit, ExactPointsGiveTheLaw) {
  std::vector<RheologyPoint> points;
  for (const double i : {0.02, 0.05, 0.1, 0.2, 0.4, 0.8})
    points.push_back({i, mu_law(i), phi_law(i)});
  const RheologyFit fit = fit_rheology(points);
  EXPECT_NEAR(fit.mu_s, 0.382, 1e-6);
  EXPECT_NEAR(fit.mu_2, 0.643, 1e-6);
  EXPECT_NEAR(fit.inertial_scale, 0.279, 1e-5);
  EXPECT_NEAR(fit.phi_max, 0.60, 1e-12);
  EXPECT_NEAR(fit.phi_slope, 0.31, 1e-12);
  EXPECT_LT(fit.mu_rms, 1e-8);
  EXPECT_TRUE(fit.friction_determined);
}

TEST(RheologyFit, StraightLineDataDoNotDetermineTheFrictionLaw) {
  // mu linear in I over the range measured: I_0 and mu_2 run away together.
  std::vector<RheologyPoint> points;
  for (const double i : {0.1, 0.15, 0.2, 0.25, 0.3})
    points.push_back({i, 0.4 + 0.3 * i, 0.58 - 0.2 * i});
  const RheologyFit fit = fit_rheology(points);
  EXPECT_FALSE(fit.friction_determined);
  EXPECT_NEAR(fit.phi_slope, 0.2, 1e-12);
}

TEST(RheologyFit, NoisyPointsWithinTheirErrors) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<RheologyPoint> points;
  for (int k = 0; k < 40; ++k) {
    const double i = 0.02 + 0.6 * k / 39.0;
    points.push_back({i, mu_law(i) + noise(rng), phi_law(i) + noise(rng)});
  }
  const RheologyFit fit = fit_rheology(points);
  EXPECT_NEAR(fit.mu_s, 0.382, 4.0 * fit.mu_s_error);
  EXPECT_NEAR(fit.mu_2, 0.643, 4.0 * fit.mu_2_error);
  EXPECT_NEAR(fit.inertial_scale, 0.279, 4.0 * fit.inertial_scale_error);
  EXPECT_NEAR(fit.phi_max, 0.60, 4.0 * fit.phi_max_error);
  EXPECT_NEAR(fit.phi_slope, 0.31, 4.0 * fit.phi_slope_error);
  EXPECT_GT(fit.mu_s_error, 0.0);
  EXPECT_NEAR(fit.mu_rms, 0.005, 0.002);
  EXPECT_TRUE(fit.friction_determined);
}

TEST(RheologyFit, RefusesTooLittleData) {
  const std::vector<RheologyPoint> three{{0.1, 0.4, 0.58}, {0.2, 0.45, 0.55}, {0.3, 0.5, 0.5}};
  EXPECT_THROW(fit_rheology(three), std::invalid_argument);
  const std::vector<RheologyPoint> bad{
      {0.1, 0.4, 0.58}, {0.0, 0.45, 0.55}, {0.3, 0.5, 0.5}, {0.4, 0.52, 0.48}};
  EXPECT_THROW(fit_rheology(bad), std::invalid_argument);
}

}  // namespace
}  // namespace segrheo::dem
