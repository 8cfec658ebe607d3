// The calibration fit ("the calibration fit on synthetic trajectories with known
// m_N and c"): trajectories drawn from the force balance of Eq. 2 plus a random walk, then
// rise_velocity.hpp and neutral_mass_fit.hpp must give back m_N and c, and their 95% intervals
// must cover the true values in about 95% of independent experiments.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "segrheo/dem/protocol/neutral_mass_fit.hpp"
#include "segrheo/dem/protocol/rise_velocity.hpp"

namespace segrheo::dem {
namespace {

constexpr double kTheta = 25.0 * std::numbers::pi / 180.0;

struct Truth {
  double neutral_mass = 11.57;  // r = 2 [paper]
  double drag = 2.0;
  double viscosity = 5.0;  // eta where the intruders are, m_S g^(1/2) d_S^(-3/2) ... (units of
                           // m_S / (d_S^(1/2) g^(-1/2)) in the paper's scaling)
  double diameter = 2.0;
  double diffusion = 0.05;  // D of the intruders, d_S^2 / sqrt(d_S / g)
};

// v_L from Eq. 2: (m_N - m_L) g cos(theta) = c pi eta d_L v_L.
double rise(const Truth& t, double mass) {
  return (t.neutral_mass - mass) * std::cos(kTheta) /
         (t.drag * std::numbers::pi * t.viscosity * t.diameter);
}

std::vector<IntruderTrajectory> synthetic(const Truth& truth, const std::vector<double>& masses,
                                          int per_mass, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double dt = 0.5;
  const int frames = 101;  // 50 time units [paper]
  std::vector<IntruderTrajectory> out;
  for (const double m : masses) {
    for (int k = 0; k < per_mass; ++k) {
      IntruderTrajectory tr;
      tr.mass = m;
      tr.diameter = truth.diameter;
      double y = 10.5;
      for (int f = 0; f < frames; ++f) {
        tr.t.push_back(f * dt);
        tr.y.push_back(y);
        y += rise(truth, m) * dt + std::sqrt(2.0 * truth.diffusion * dt) * gauss(rng);
      }
      out.push_back(std::move(tr));
    }
  }
  return out;
}

std::vector<NeutralMassPoint> points_of(const std::vector<RiseVelocity>& v, double viscosity) {
  std::vector<NeutralMassPoint> points;
  for (const auto& r : v) {
    points.push_back(
        {r.mass, viscosity * r.diameter * r.velocity, viscosity * r.diameter * r.standard_error});
  }
  return points;
}

TEST(NeutralMassFit, ExactPointsGiveExactParameters) {
  const Truth truth;
  std::vector<NeutralMassPoint> points;
  for (const double m : {4.0, 8.0, 12.0, 16.0}) {
    points.push_back({m, truth.viscosity * truth.diameter * rise(truth, m), 0.0});
  }
  points[1].x *= 1.0 + 1e-9;  // an unweighted fit needs residuals to scale its covariance
  const NeutralMassFit fit = fit_neutral_mass(points, kTheta);
  EXPECT_NEAR(fit.neutral_mass, truth.neutral_mass, 1e-7);
  EXPECT_NEAR(fit.drag, truth.drag, 1e-8);
  EXPECT_FALSE(fit.weighted);
  EXPECT_EQ(fit.dof, 2);
  EXPECT_NEAR(fit.quantile, 4.302653, 1e-6);
  EXPECT_LT(fit.neutral_mass_low, truth.neutral_mass);
  EXPECT_GT(fit.neutral_mass_high, truth.neutral_mass);
  EXPECT_LT(fit.neutral_mass_high - fit.neutral_mass_low, 1e-5);
}

TEST(NeutralMassFit, RecoversSyntheticCalibration) {
  const Truth truth;
  std::mt19937_64 rng(2021);
  const auto trajectories = synthetic(truth, {4.0, 8.0, 12.0, 16.0}, 360, rng);
  const auto velocities = rise_velocities(trajectories);
  ASSERT_EQ(velocities.size(), 4u);
  for (const auto& v : velocities) {
    EXPECT_EQ(v.trajectories, 360u);
    // The random walk's slope has standard error sqrt(12 D / T^3 ...) ~ the spread measured.
    EXPECT_NEAR(v.velocity, rise(truth, v.mass), 5.0 * v.standard_error);
    EXPECT_GT(v.standard_error, 0.0);
  }
  const NeutralMassFit fit = fit_neutral_mass(points_of(velocities, truth.viscosity), kTheta);
  EXPECT_TRUE(fit.weighted);
  EXPECT_TRUE(fit.neutral_mass_bounded);
  EXPECT_TRUE(fit.drag_bounded);
  EXPECT_NEAR(fit.neutral_mass, truth.neutral_mass, 0.1 * truth.neutral_mass);
  EXPECT_NEAR(fit.drag, truth.drag, 0.1 * truth.drag);
  EXPECT_LT(fit.neutral_mass_low, fit.neutral_mass);
  EXPECT_GT(fit.neutral_mass_high, fit.neutral_mass);
  EXPECT_LT(fit.drag_low, fit.drag);
  EXPECT_GT(fit.drag_high, fit.drag);
}

// The intervals mean what they say: over 400 independent synthetic calibrations (4 masses x 20
// trajectories each) the 95% intervals of m_N and of c cover the truth 91-99% of the time (the
// binomial 99.9% range of 400 draws at p = 0.95 is 0.92-0.98).
TEST(NeutralMassFit, IntervalsCoverTheTruthAboutNinetyFivePercent) {
  const Truth truth;
  std::mt19937_64 rng(7);
  int covered_mass = 0, covered_drag = 0;
  const int experiments = 400;
  for (int e = 0; e < experiments; ++e) {
    const auto velocities = rise_velocities(synthetic(truth, {4.0, 8.0, 12.0, 16.0}, 20, rng));
    const NeutralMassFit fit = fit_neutral_mass(points_of(velocities, truth.viscosity), kTheta);
    covered_mass +=
        fit.neutral_mass_low <= truth.neutral_mass && truth.neutral_mass <= fit.neutral_mass_high;
    covered_drag += fit.drag_low <= truth.drag && truth.drag <= fit.drag_high;
  }
  EXPECT_GE(covered_mass, static_cast<int>(0.91 * experiments));
  EXPECT_LE(covered_mass, static_cast<int>(0.99 * experiments));
  EXPECT_GE(covered_drag, static_cast<int>(0.91 * experiments));
  EXPECT_LE(covered_drag, static_cast<int>(0.99 * experiments));
}

TEST(NeutralMassFit, FlatDataGiveAnUnboundedNeutralMass) {
  // x independent of m_L within its errors: no crossing of zero can be located.
  const std::vector<NeutralMassPoint> points{
      {4.0, 0.10, 0.05}, {8.0, 0.12, 0.05}, {12.0, 0.09, 0.05}, {16.0, 0.11, 0.05}};
  const NeutralMassFit fit = fit_neutral_mass(points, kTheta);
  EXPECT_FALSE(fit.neutral_mass_bounded);
  EXPECT_FALSE(fit.drag_bounded);
}

TEST(NeutralMassFit, TwoPointsWithoutErrorsHaveNoInterval) {
  const std::vector<NeutralMassPoint> two{{4.0, 0.2, 0.0}, {16.0, -0.1, 0.0}};
  const NeutralMassFit fit = fit_neutral_mass(two, kTheta);
  EXPECT_DOUBLE_EQ(fit.neutral_mass, 4.0 + 12.0 * 0.2 / 0.3);
  EXPECT_FALSE(fit.neutral_mass_bounded);
  EXPECT_FALSE(fit.drag_bounded);
}

TEST(NeutralMassFit, RejectsBadInput) {
  const std::vector<NeutralMassPoint> one_mass{{4.0, 0.1, 0.01}, {4.0, 0.2, 0.01}};
  EXPECT_THROW(fit_neutral_mass(one_mass, kTheta), std::invalid_argument);
  const std::vector<NeutralMassPoint> mixed{{4.0, 0.1, 0.01}, {8.0, 0.2, 0.0}};
  EXPECT_THROW(fit_neutral_mass(mixed, kTheta), std::invalid_argument);
  const std::vector<NeutralMassPoint> negative{{4.0, 0.1, -0.01}, {8.0, 0.2, 0.01}};
  EXPECT_THROW(fit_neutral_mass(negative, kTheta), std::invalid_argument);
}

TEST(StudentT, TableAndSeries) {
  EXPECT_NEAR(student_t_975(1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_975(30), 2.0423, 1e-4);
  EXPECT_NEAR(student_t_975(31), 2.0395, 1e-4);    // R: qt(0.975, 31)
  EXPECT_NEAR(student_t_975(60), 2.0003, 1e-4);    // qt(0.975, 60)
  EXPECT_NEAR(student_t_975(1000), 1.9623, 1e-4);  // qt(0.975, 1000)
  EXPECT_THROW(student_t_975(0), std::invalid_argument);
}

TEST(RiseVelocity, RejectsMixedGroups) {
  IntruderTrajectory a{0, 0, 4.0, 2.0, {0.0, 1.0}, {0.0, 1.0}};
  IntruderTrajectory b{0, 1, 8.0, 2.0, {0.0, 1.0}, {0.0, 1.0}};
  const std::vector<IntruderTrajectory> mixed{a, b};
  EXPECT_THROW(rise_velocity(mixed), std::invalid_argument);
  const auto grouped = rise_velocities(mixed);
  ASSERT_EQ(grouped.size(), 2u);
  EXPECT_DOUBLE_EQ(grouped[0].velocity, 1.0);
  EXPECT_DOUBLE_EQ(grouped[0].mean_height, 0.5);
}

}  // namespace
}  // namespace segrheo::dem
