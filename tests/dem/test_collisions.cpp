// Two-grain collisions integrated by the engine, against the closed forms of the linear
// spring-dashpot (spring_dashpot.hpp) and of a frictional collision of spheres.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/simulation.hpp"
#include "segrheo/dem/engine/spring_dashpot.hpp"

namespace segrheo::dem {
namespace {

using testing::colliding_pair;
using testing::open_box;

SimulationSettings no_gravity() {
  SimulationSettings s;
  s.g = 0.0;
  return s;
}

struct Collision {
  double restitution = 0.0;   // -(v_rel . n) after / (v_rel . n) before
  double contact_time = 0.0;  // between the zero crossings of the overlap, interpolated
  double m_eff = 0.0;
  double gamma_n = 0.0;  // the pair's damping rate, eta_n / m_eff
  int contact_steps = 0;
};

// Runs a head-on collision (relative normal speed 1, initial gap `gap`) of grains of diameters
// d0, d1; grain 1 frozen (a grain of the base) if asked.
Collision head_on(double d0, double d1, const SimulationSettings& settings, double gap,
                  bool frozen1) {
  ParticleStore p = colliding_pair(d0, d1, 1.0, 0.0, gap);
  if (frozen1) {
    p.set_frozen(1, true);
    p.velocity()[1] = {};
    p.velocity()[0] = {1.0, 0.0, 0.0};
  }
  Simulation sim(std::move(p), open_box(), settings);
  const double radius_sum = 0.5 * (d0 + d1);
  const auto overlap = [&] {
    return radius_sum - norm(sim.particles().position()[0] - sim.particles().position()[1]);
  };
  Collision c;
  const double m0 = sim.particles().mass()[0], m1 = sim.particles().mass()[1];
  c.m_eff = frozen1 ? m0 : reduced_mass(m0, m1);
  c.gamma_n = sim.contact_law().normal_damping(c.m_eff) / c.m_eff;
  const double v_before = sim.particles().velocity()[0].x - sim.particles().velocity()[1].x;
  double previous = overlap(), t_start = -1.0, t_end = -1.0;
  const double dt = settings.dt;
  for (int step = 1; step < 20000 && t_end < 0.0; ++step) {
    sim.step();
    const double now = overlap();
    const double t = sim.time();
    if (previous <= 0.0 && now > 0.0) t_start = t - dt * now / (now - previous);
    if (previous > 0.0 && now <= 0.0) t_end = t - dt * now / (now - previous);
    if (now > 0.0) ++c.contact_steps;
    previous = now;
  }
  EXPECT_GT(t_end, 0.0) << "the grains did not separate";
  const double v_after = sim.particles().velocity()[0].x - sim.particles().velocity()[1].x;
  c.restitution = -v_after / v_before;
  c.contact_time = t_end - t_start;
  return c;
}

// The first contact happens somewhere inside a step, and the dashpot force -eta v_n switches on
// at once (unlike the spring force, which starts from zero): velocity Verlet applies it over the
// whole step, so the damping impulse of one collision is off by up to eta v dt / 2 at first touch
// and at separation. The restitution of one collision is therefore exact only to within
// gamma dt (1 + e) / 2 (4.8e-3 for two small grains at dt = 1e-4), with a sign that depends on
// the phase of the first touch. Over the phases (the initial gap swept over one step's travel)
// that error averages out: the mean is what a flow of many collisions sees.
void expect_closed_form(double d0, double d1, const SimulationSettings& s, double e_expected,
                        const char* label, bool frozen1 = false) {
  constexpr int kPhases = 16;
  double e_sum = 0.0, t_sum = 0.0, worst = 0.0;
  Collision c;
  for (int k = 0; k < kPhases; ++k) {
    c = head_on(d0, d1, s, 5e-4 + s.dt * (k + 0.5) / kPhases, frozen1);
    e_sum += c.restitution;
    t_sum += c.contact_time;
    worst = std::max(worst, std::fabs(c.restitution - e_expected));
  }
  const double e_mean = e_sum / kPhases;
  const double t_c = contact_time(c.gamma_n, s.contact.k_n, c.m_eff);  // pi/sqrt(k/m - g^2/4)
  const double t_mean = t_sum / kPhases;
  const double phase_bound = c.gamma_n * s.dt * (1.0 + e_expected) / 2.0;
  std::printf(
      "%-16s m_eff = %.4f: e_n = %.6f mean over %d phases (expected %.6f), worst single "
      "%.1e (bound %.1e); t_c = %.6e (closed form %.6e, ratio %.5f, %d steps)\n",
      label, c.m_eff, e_mean, kPhases, e_expected, worst, phase_bound, t_mean, t_c, t_mean / t_c,
      c.contact_steps);
  std::fflush(stdout);
  EXPECT_NEAR(e_mean, e_expected, 1e-3) << label;
  EXPECT_LT(worst, phase_bound + 5e-4) << label;
  EXPECT_NEAR(t_mean / t_c, 1.0, 2e-3) << label;
  // The residual is velocity Verlet's, understood to leading order: the dashpot sees the
  // half-step velocity v(t - dt/2), which stiffens the contact by a factor 1 + gamma dt / 2 (and
  // scales the damping alike), shortening t_c by gamma dt / 4; the discrete oscillator is faster
  // by (omega dt)^2 / 24.
  const double omega = std::acos(-1.0) / t_c;
  const double discrete = t_c * (1.0 - c.gamma_n * s.dt / 4.0 - omega * omega * s.dt * s.dt / 24.0);
  EXPECT_NEAR(t_mean / discrete, 1.0, 2e-4) << label;
}

TEST(HeadOnCollision, RestitutionIs088ForEveryPairOfMasses) {
  const SimulationSettings s = no_gravity();
  expect_closed_form(1.0, 1.0, s, 0.88, "S-S (m 1, 1)");
  expect_closed_form(1.0, 2.0, s, 0.88, "S-L (m 1, 8)");
  expect_closed_form(2.0, 2.0, s, 0.88, "L-L (m 8, 8)");
  expect_closed_form(1.0, 1.0, s, 0.88, "S-base (frozen)", true);
}

TEST(HeadOnCollision, LammpsConventionLetsRestitutionDriftWithMass) {
  SimulationSettings s = no_gravity();
  // gran/hooke/history with gamma_n = 51.43: e_n = 0.88 between small grains only, (SD4).
  s.contact = HookeHistoryParameters::lammps(2e5, 51.43, 0.5 * 51.43, 0.5);
  const double e_ss = restitution_for_damping_rate(51.43, 2e5, 0.5);
  const double e_sl = restitution_for_damping_rate(51.43, 2e5, 8.0 / 9.0);
  const double e_ll = restitution_for_damping_rate(51.43, 2e5, 4.0);
  EXPECT_NEAR(e_ss, 0.88, 1e-4);
  EXPECT_LT(e_sl, 0.85);
  EXPECT_LT(e_ll, 0.70);
  expect_closed_form(1.0, 1.0, s, e_ss, "lammps S-S");
  expect_closed_form(1.0, 2.0, s, e_sl, "lammps S-L");
  expect_closed_form(2.0, 2.0, s, e_ll, "lammps L-L");
  EXPECT_DOUBLE_EQ(head_on(1.0, 2.0, s, 1e-3, false).gamma_n, 51.43);
}

// An oblique collision of two equal grains (d = 1) without damping (e_n = 1, gamma_t = 0), so
// that the closed forms are simple. The relative velocity is (v_n, v_t, 0) with n = x. The closed
// forms hold in the small-angle limit: during the contact (t_c = 5e-3 whatever the speed) the
// grains slide past each other by v_t t_c, which turns the normal by that angle and opens the gap
// by (v_t t_c)^2 / 2, against an overlap of v_n sqrt(m_eff / k_n), and changes v_n by
// v_t^2 t_c relative to v_n (so also does the sliding while the gap closes: the gap is 1e-7 here).
// Slow grains (v_n = 0.002) keep these below 1e-4; at v_n = 1, v_t = 5 they cost 6% of the
// normal impulse.
struct Oblique {
  double max_stick_error = 0.0;                // max |F_t + k_t s| / |F_t| over the contact steps
  double max_ratio = 0.0;                      // max |F_t| / (mu |F_n|)
  double min_ratio = 1e300;                    // min |F_t| / (mu |F_n|) over the steps with F_n > 0
  double ratio_at_peak = 0.0;                  // |F_t| / |F_n| at the deepest overlap
  double slip_before = 0.0, slip_after = 0.0;  // contact-point tangential velocity along y
  double normal_impulse = 0.0, tangential_impulse = 0.0;  // on grain 0
  int steps = 0;
  int steps_at_limit = 0;  // steps with |F_t| = mu |F_n|
};

Oblique oblique(double v_n, double v_t) {
  SimulationSettings s = no_gravity();
  s.contact.restitution = 1.0;
  s.contact.gamma_t_over_gamma_n = 0.0;
  ParticleStore p = colliding_pair(1.0, 1.0, v_n, v_t, 1e-7);
  Simulation sim(std::move(p), open_box(), s);
  const double k_t = sim.contact_law().k_t(), mu = s.contact.friction;
  const auto slip = [&] {  // (HH1) with the current normal
    const auto x = sim.particles().position();
    const auto v = sim.particles().velocity();
    const auto w = sim.particles().angular_velocity();
    const Vec3 n = (x[0] - x[1]) * (1.0 / norm(x[0] - x[1]));
    const Vec3 rel = v[0] - v[1];
    return (rel - dot(rel, n) * n + cross(n, 0.5 * w[0] + 0.5 * w[1])).y;
  };
  Oblique o;
  o.slip_before = slip();
  const Vec3 p0 = sim.particles().velocity()[0];
  double deepest = 0.0;
  bool touched = false;
  for (int step = 0; step < 20000; ++step) {
    sim.step();
    const auto x = sim.particles().position();
    const double r = norm(x[0] - x[1]);
    if (r >= 1.0) {
      if (touched) break;
      continue;
    }
    touched = true;
    ++o.steps;
    const Vec3 n = (x[0] - x[1]) * (1.0 / r);
    const Vec3 f = sim.particles().force()[0];
    const double f_n = dot(f, n);
    const Vec3 f_t = f - f_n * n;
    const Vec3 shear = sim.history().shear_of(sim.neighbours(), 0, 1);
    if (norm(f_t) > 0.0) {
      o.max_stick_error = std::max(o.max_stick_error, norm(f_t + k_t * shear) / norm(f_t));
    }
    o.max_ratio = std::max(o.max_ratio, norm(f_t) / (mu * std::fabs(f_n)));
    if (norm(f_t) >= (1.0 - 1e-9) * mu * std::fabs(f_n)) ++o.steps_at_limit;
    if (f_n > 1e-3 * 2e5 * 1e-3 * v_n) o.min_ratio = std::min(o.min_ratio, norm(f_t) / (mu * f_n));
    if (1.0 - r > deepest) {
      deepest = 1.0 - r;
      o.ratio_at_peak = norm(f_t) / std::fabs(f_n);
    }
  }
  o.slip_after = slip();
  // Impulse on grain 0 (mass 1) split along the incoming normal x and tangent y.
  const Vec3 dp = sim.particles().velocity()[0] - p0;
  o.normal_impulse = dp.x;
  o.tangential_impulse = dp.y;
  return o;
}

TEST(ObliqueCollision, BelowTheCoulombLimitTheSpringSticksAndReversesTheSlip) {
  // v_t / v_n = 1 < 7 mu / 2: with k_t = 2/7 k_n the tangential spring oscillates at the normal
  // frequency, so |F_t| / |F_n| = (2/7) v_t / v_n throughout and the slip of the contact point
  // is exactly reversed (tangential restitution -1) in the small-angle limit.
  const Oblique o = oblique(0.002, 0.002);
  std::printf(
      "sticking: %d steps (%d at the limit), max |F_t + k_t s|/|F_t| = %.2e, max |F_t|/(mu F_n) = "
      "%.4f, "
      "|F_t|/|F_n| at peak = %.5f (2/7 = %.5f), slip %.6f -> %.6f\n",
      o.steps, o.steps_at_limit, o.max_stick_error, o.max_ratio, o.ratio_at_peak, 2.0 / 7.0,
      o.slip_before, o.slip_after);
  EXPECT_LT(o.max_stick_error, 1e-12);
  // The spring starts a fraction of a step ahead of the overlap (s gets a full v_t dt at the first
  // contact step, delta less), so it reaches the limit as delta -> 0 at the very end, no sooner.
  EXPECT_LE(o.steps_at_limit, 2);
  EXPECT_NEAR(o.ratio_at_peak, 2.0 / 7.0, 0.01 * 2.0 / 7.0);
  EXPECT_NEAR(o.slip_after / o.slip_before, -1.0, 2e-3);
}

TEST(ObliqueCollision, BeyondTheCoulombLimitTheContactSlidesAtMuFn) {
  // v_t / v_n = 5 > (7/2) mu (1 + e) = 3.5: gross sliding through the whole contact. Then
  // |F_t| = mu |F_n| at every step, the tangential impulse is mu times the normal one, and the
  // slip drops by (7/2) mu (1 + e) v_n = 3.5 v_n (the 7/2 = 1 + m r^2 / I of a sphere).
  const Oblique o = oblique(0.002, 0.01);
  std::printf(
      "sliding: %d steps, |F_t|/(mu F_n) in [%.12f, %.12f], J_t/J_n = %.5f, slip %.6f -> "
      "%.6f (closed form %.6f)\n",
      o.steps, o.min_ratio, o.max_ratio, o.tangential_impulse / o.normal_impulse, o.slip_before,
      o.slip_after, o.slip_before - 3.5 * 0.002);
  EXPECT_LT(o.max_stick_error, 1e-12);  // the reset spring still gives the force, F_t = -k_t s
  EXPECT_NEAR(o.max_ratio, 1.0, 1e-12);
  EXPECT_NEAR(o.min_ratio, 1.0, 1e-12);
  EXPECT_NEAR(o.tangential_impulse / o.normal_impulse, 0.5, 1e-3);
  EXPECT_NEAR(o.normal_impulse / (-2.0 * 0.5 * 0.002), 1.0, 1e-3);  // -(1 + e) m_eff v_n on 0
  EXPECT_NEAR(o.slip_after / (o.slip_before - 3.5 * 0.002), 1.0, 2e-3);
}

}  // namespace
}  // namespace segrheo::dem
