// The contact law on its own (HookeHistory, spring_dashpot closed forms): no integrator, the
// kinematics are imposed, so every number is exact up to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "segrheo/dem/engine/hooke_history.hpp"
#include "segrheo/dem/engine/spring_dashpot.hpp"

namespace segrheo::dem {
namespace {

constexpr double kDt = 1e-4;

TEST(SpringDashpot, DampingForRestitutionInvertsRestitutionForDamping) {
  for (double e : {0.3, 0.7, 0.88, 0.99, 1.0}) {
    for (double m_eff : {0.5, 8.0 / 9.0, 4.0, 1.0}) {
      const double gamma = damping_rate_for_restitution(e, 2e5, m_eff);
      EXPECT_NEAR(restitution_for_damping_rate(gamma, 2e5, m_eff), e, 1e-14);
      // (SD3) with (SD5): t_c = sqrt(m_eff/k) sqrt(pi^2 + ln^2 e).
      const double ln_e = std::log(e);
      EXPECT_NEAR(
          contact_time(gamma, 2e5, m_eff),
          std::sqrt(m_eff / 2e5) * std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e),
          1e-15);
    }
  }
  EXPECT_THROW((void)damping_rate_for_restitution(0.0, 2e5, 1.0), std::invalid_argument);
  EXPECT_THROW((void)damping_rate_for_restitution(1.1, 2e5, 1.0), std::invalid_argument);
  EXPECT_THROW((void)contact_time(1e4, 2e5, 1.0), std::invalid_argument);  // overdamped
}

TEST(HookeHistory, FixedRestitutionScalesDampingWithTheReducedMass) {
  const HookeHistory law;  // the defaults: k_n = 2e5, e = 0.88, gamma_t = gamma_n / 2
  for (double m_eff : {0.5, 8.0 / 9.0, 4.0}) {
    const double gamma_n = law.normal_damping(m_eff) / m_eff;
    EXPECT_NEAR(restitution_for_damping_rate(gamma_n, law.k_n(), m_eff), 0.88, 1e-14);
    EXPECT_DOUBLE_EQ(law.tangential_damping(m_eff), 0.5 * law.normal_damping(m_eff));
  }
  EXPECT_DOUBLE_EQ(law.k_t(), 2.0 / 7.0 * 2e5);
}

TEST(HookeHistory, LammpsConventionUsesFixedRatesTimesReducedMass) {
  const HookeHistory law(HookeHistoryParameters::lammps(2e5, 50.0, 25.0, 0.5));
  for (double m_eff : {0.5, 8.0 / 9.0, 4.0}) {
    EXPECT_DOUBLE_EQ(law.normal_damping(m_eff), 50.0 * m_eff);
    EXPECT_DOUBLE_EQ(law.tangential_damping(m_eff), 25.0 * m_eff);
  }
  // e_n then drifts with the masses, (SD4): 0.883 for S-S, lower for heavier pairs.
  EXPECT_NEAR(restitution_for_damping_rate(50.0, 2e5, 0.5), 0.8831, 1e-4);
  EXPECT_LT(restitution_for_damping_rate(50.0, 2e5, 4.0), 0.75);
}

TEST(HookeHistory, RejectsInvalidParameters) {
  HookeHistoryParameters p;
  p.k_n = 0.0;
  EXPECT_THROW(HookeHistory{p}, std::invalid_argument);
  p = {};
  p.friction = -0.1;
  EXPECT_THROW(HookeHistory{p}, std::invalid_argument);
  p = {};
  p.restitution = 0.0;
  EXPECT_THROW(HookeHistory{p}, std::invalid_argument);
}

// A contact held at overlap 1e-3 along n = x, slipping along y at speed u: s grows by u dt a
// step; below the Coulomb limit F_t = -(k_t s + eta_t u) exactly (HH4); beyond it |F_t| = mu F_n
// and s is reset to what gives that force (HH5); when the slip reverses, the spring unloads from
// there (the history remembers the sliding).
void check_stick_slip(double gamma_t_over_gamma_n) {
  HookeHistoryParameters p;
  p.gamma_t_over_gamma_n = gamma_t_over_gamma_n;
  const HookeHistory law(p);
  const double m_eff = 0.5, overlap = 1e-3, u = 1.0;
  const Vec3 d{1.0 - overlap, 0.0, 0.0};
  const double eta_t = law.tangential_damping(m_eff);
  const double f_n = law.k_n() * overlap;  // no normal velocity: no normal damping
  const double limit = 0.5 * f_n;
  Vec3 shear{};
  int sliding_steps = 0, sticking_steps = 0;
  for (int step = 1; step <= 40; ++step) {
    const PairForce pf = law.evaluate(d, norm2(d), 1.0, {0.0, u, 0.0}, {}, m_eff, kDt, true, shear);
    EXPECT_NEAR(pf.force.x, f_n, 1e-12 * f_n);
    EXPECT_NEAR(pf.overlap, overlap, 1e-15);
    const double sticking_force = law.k_t() * step * u * kDt + eta_t * u;
    if (sticking_force <= limit) {
      ++sticking_steps;
      EXPECT_NEAR(shear.y, step * u * kDt, 1e-15);
      EXPECT_NEAR(pf.force.y, -sticking_force, 1e-12 * sticking_force);
    } else {
      ++sliding_steps;
      EXPECT_NEAR(pf.force.y, -limit, 1e-12 * limit);
      // The reset spring reproduces the limiting force through (HH4).
      EXPECT_NEAR(law.k_t() * shear.y + eta_t * u, limit, 1e-12 * limit);
    }
    EXPECT_DOUBLE_EQ(shear.x, 0.0);
    EXPECT_DOUBLE_EQ(pf.n_cross_ft.z, pf.force.y);  // n x F_t with n = x
  }
  EXPECT_GT(sticking_steps, 5);
  EXPECT_GT(sliding_steps, 5);
  // Reverse the slip: the spring unloads from its reset length, below the limit again.
  const double s_before = shear.y;
  const PairForce back =
      law.evaluate(d, norm2(d), 1.0, {0.0, -u, 0.0}, {}, m_eff, kDt, true, shear);
  EXPECT_NEAR(shear.y, s_before - u * kDt, 1e-15);
  EXPECT_NEAR(back.force.y, -(law.k_t() * shear.y - eta_t * u), 1e-12 * limit);
  EXPECT_LT(std::fabs(back.force.y), limit);
}

TEST(HookeHistory, TangentialSpringSticksBelowAndSlidesAtTheCoulombLimit) {
  check_stick_slip(0.5);  // LAMMPS's default tangential damping
}

TEST(HookeHistory, WithoutTangentialDampingTheForceIsKtTimesTheShear) { check_stick_slip(0.0); }

TEST(HookeHistory, ShearIsKeptInTheTangentPlaneAsTheContactRotates) {
  const double angle = 0.05;
  const Vec3 d{std::cos(angle) * 0.999, std::sin(angle) * 0.999, 0.0};
  const Vec3 n = d * (1.0 / 0.999);
  for (bool preserve : {false, true}) {
    HookeHistoryParameters p;
    p.friction = 10.0;  // keep the spring below the limit
    p.preserve_shear_magnitude = preserve;
    const HookeHistory law(p);
    Vec3 shear{0.0, 1e-4, 0.0};  // tangent to the old normal x
    (void)law.evaluate(d, norm2(d), 1.0, {}, {}, 0.5, kDt, true, shear);
    EXPECT_NEAR(dot(shear, n), 0.0, 1e-20);
    const double expected = preserve ? 1e-4 : 1e-4 * std::cos(angle);  // projection shortens
    EXPECT_NEAR(norm(shear), expected, 1e-18);
  }
}

TEST(HookeHistory, RollingContributesToTheSlipOfTheContactPoint) {
  // (HH1): grain i spins with w about z, grain j is at rest, n = x points from j to i. The contact
  // point of i sits at -r_i n from its centre and moves with (0, 0, w) x (-r_i, 0, 0) =
  // (0, -r_i w, 0), which is n x (r_i w_i): the shear grows by -r_i w dt along y.
  const HookeHistory law;
  const Vec3 d{0.999, 0.0, 0.0};
  Vec3 shear{};
  const double w = 2.0, r_i = 0.5;
  (void)law.evaluate(d, norm2(d), 1.0, {}, {0.0, 0.0, r_i * w}, 0.5, kDt, true, shear);
  EXPECT_NEAR(shear.y, -r_i * w * kDt, 1e-18);
}

}  // namespace
}  // namespace segrheo::dem
