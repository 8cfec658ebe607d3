// Energy conservation without damping or friction: a granular gas of 27 grains in a periodic box
// (every axis periodic here, so that no grain escapes), over about a hundred collisions.
//
// Velocity Verlet conserves a shadow energy with no drift, but each collision leaves a random
// error of the pair's energy of rms (omega dt)^2 / 8 (the force's slope jumps from 0 to k at
// first touch, in the middle of a step; measured on one pair: rms 5.3e-4 at omega dt = 0.063,
// scaling as dt^2). With the production k_n = 2e5 and dt = 1e-4 (omega dt = 0.063, 50 steps a
// contact) the total energy therefore wanders by ~1e-4 over a hundred collisions: that is the
// accuracy the default time step buys, and is checked as such. The 1e-6 bound is checked with
// omega dt = 2e-3, where the same analysis predicts ~1e-7.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {
namespace {

struct Drift {
  double relative_energy_change = 0.0;
  double momentum = 0.0;  // |total momentum| at the end (zero at the start)
  std::int64_t rebuilds = 0;
  double collisions_estimate = 0.0;
};

Drift run_gas(double k_n, double dt, double duration) {
  SimulationSettings s;
  s.g = 0.0;
  s.dt = dt;
  s.contact.k_n = k_n;
  s.contact.restitution = 1.0;  // no normal damping
  s.contact.friction = 0.0;     // no tangential force at all
  const double side = 4.0;
  Simulation sim(testing::granular_gas(27, side, 0.6, 11), Box::fully_periodic(side, side, side),
                 s);
  const double e0 = sim.energy().total();
  const auto steps = static_cast<std::int64_t>(std::llround(duration / dt));
  double contact_steps = 0.0;
  for (std::int64_t i = 0; i < steps; ++i) {
    sim.step();
    contact_steps += sim.last_overlap().contacts;
  }
  Drift d;
  d.relative_energy_change = (sim.energy().total() - e0) / e0;
  Vec3 momentum{};
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    momentum += sim.particles().mass()[i] * sim.particles().velocity()[i];
  }
  d.momentum = norm(momentum);
  d.rebuilds = sim.neighbours().builds();
  // Contact steps over the steps of one contact (t_c = pi sqrt(m_eff / k) with m_eff = 1/2).
  d.collisions_estimate = contact_steps / (std::acos(-1.0) * std::sqrt(0.5 / k_n) / dt);
  return d;
}

TEST(EnergyConservation, NoDriftBeyondRoundOffAtSmallOmegaDt) {
  const double k_n = 2e4, dt = 1e-5;  // omega dt = sqrt(k / m_eff) dt = 2e-3
  const Drift d = run_gas(k_n, dt, 2.5);
  std::printf(
      "omega dt = %.1e: %.0f collisions, %lld list builds, relative energy change %.2e, "
      "|momentum| %.1e\n",
      std::sqrt(k_n / 0.5) * dt, d.collisions_estimate, static_cast<long long>(d.rebuilds),
      d.relative_energy_change, d.momentum);
  EXPECT_GT(d.collisions_estimate, 50.0);
  EXPECT_GT(d.rebuilds, 10);
  EXPECT_LT(std::fabs(d.relative_energy_change), 1e-6);
  EXPECT_LT(d.momentum, 1e-12);
}

TEST(EnergyConservation, ProductionTimeStepKeepsEnergyToTheExpectedAccuracy) {
  const double k_n = 2e5, dt = 1e-4;  // omega dt = 0.063
  const Drift d = run_gas(k_n, dt, 2.5);
  std::printf("omega dt = %.1e: %.0f collisions, relative energy change %.2e\n",
              std::sqrt(k_n / 0.5) * dt, d.collisions_estimate, d.relative_energy_change);
  EXPECT_GT(d.collisions_estimate, 50.0);
  EXPECT_LT(std::fabs(d.relative_energy_change), 2e-3);
  EXPECT_LT(d.momentum, 1e-12);
}

}  // namespace
}  // namespace segrheo::dem
