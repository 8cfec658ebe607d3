// The mu(I), phi(I) fit of several inclines: exact points give back the law,
// noisy points give it back within a few standard errors, and too few points are refused.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "segrheo/dem/protocol/rheology_fit.hpp"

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

// The points of a tiny sweep (cases/dem/rheology_tiny.yaml: a 6 x 6 box, one time unit of
// averaging) scatter so much that Levenberg-Marquardt does not converge (it wanders to I_0 -> 0,
// where mu_s is free). That is an undetermined law, not an error: phi(I) is still fitted.
TEST(RheologyFit, ScatteredPointsThatDoNotConvergeLeaveTheLawUndetermined) {
  const std::vector<RheologyPoint> points{
      {0.0866936, 0.333985, 0.562028}, {0.0761485, 0.275597, 0.549768},
      {0.0979811, 0.265134, 0.471635}, {0.122023, 0.268267, 0.423908},
      {0.192991, 0.352114, 0.369995},  {0.268112, 0.0983404, 0.331451},
      {0.0202321, 0.310533, 0.315972}, {0.0928766, 0.592952, 0.591639},
      {0.101041, 0.478472, 0.584203},  {0.119531, 0.502697, 0.55049},
      {0.129724, 0.353987, 0.579992},  {0.0597047, 0.437859, 0.573275},
      {0.0963901, 0.458461, 0.589527}, {0.174448, 0.476967, 0.550742},
      {0.263047, 0.48033, 0.556102},   {0.0815797, 0.465847, 0.574984},
      {0.123585, 0.45541, 0.587324},   {0.155318, 0.564654, 0.57066},
      {0.163789, 0.507429, 0.546773}};
  RheologyFit fit;
  ASSERT_NO_THROW(fit = fit_rheology(points));
  EXPECT_FALSE(fit.friction_converged);
  EXPECT_FALSE(fit.friction_determined);
  EXPECT_TRUE(std::isinf(fit.mu_s_error));
  EXPECT_TRUE(std::isfinite(fit.phi_max));
  EXPECT_GT(fit.phi_max_error, 0.0);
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
