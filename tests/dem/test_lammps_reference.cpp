// DampingMode::lammps_convention against LAMMPS itself: two small scenes run with the Debian
// package (LAMMPS 29 Sep 2021 - Update 2, `lmp -in in.oblique`), whose final states (dumped with
// %.17g) are kept below. The engine reproduces them to round-off: compared step by step over the
// 300 steps of in.oblique, the largest differences were 3e-20 in position, 6e-17 in velocity,
// 2e-16 in angular velocity and 9e-14 in force (of order 100): the same equations, summed in
// another order.
//
// in.oblique (a small and a large grain, spinning, sliding past each other):
//   units lj / atom_style sphere / boundary p m p / region box block 0 10 -5 5 0 10
//   create_box 1 box / create_atoms 1 single 4.2495 0.0 5.0 / create_atoms 1 single 5.7505 0.0 5.0
//   set atom 1 diameter 1.0 / set atom 1 mass 1.0 / set atom 2 diameter 2.0 / set atom 2 mass 8.0
//   velocity (atom 1) set 0.8 0.7 0.0 / velocity (atom 2) set -0.1 0.0 0.0
//   set atom 1 omega 0.0 3.0 -2.0
//   pair_style gran/hooke/history 200000 NULL 51.43 NULL 0.5 1 / pair_coeff * *
//   neighbor 0.2 bin / neigh_modify delay 0 every 1 check yes / comm_modify vel yes
//   timestep 1e-4 / fix 1 all nve/sphere / run 300
// in.frozen (a grain bouncing off a frozen one under gravity tilted by 25 degrees): as above but
//   create_atoms 1 single 5.0 0.0 5.0 / create_atoms 1 single 5.3 0.96 5.1, both d = 1, m = 1;
//   velocity (atom 2) set 0.3 -0.8 -0.2 / set atom 2 omega 1.0 0.0 4.0
//   fix 1 grain nve/sphere / fix 2 base freeze
//   fix 3 grain gravity 1.0 vector 0.42261826174069944 -0.90630778703664994 0.0 / run 400
#include <gtest/gtest.h>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {
namespace {

struct Reference {
  Vec3 position, velocity, omega;
};

void expect_matches(const Simulation& sim, std::size_t i, const Reference& lammps) {
  const auto& p = sim.particles();
  EXPECT_LT(norm(sim.box().minimum_image(p.position()[i] - lammps.position)), 1e-13) << i;
  EXPECT_LT(norm(p.velocity()[i] - lammps.velocity), 1e-13) << i;
  EXPECT_LT(norm(p.angular_velocity()[i] - lammps.omega), 1e-13) << i;
}

SimulationSettings lammps_settings() {
  SimulationSettings s;
  s.g = 0.0;
  s.contact = HookeHistoryParameters::lammps(2e5, 51.43, 0.5 * 51.43, 0.5);
  return s;
}

TEST(LammpsReference, ObliqueSpinningCollisionMatchesGranHookeHistory) {
  ParticleStore p;
  p.add_sphere({4.2495, 0.0, 5.0}, 1.0);
  p.add_sphere({5.7505, 0.0, 5.0}, 2.0);
  p.velocity()[0] = {0.8, 0.7, 0.0};
  p.velocity()[1] = {-0.1, 0.0, 0.0};
  p.angular_velocity()[0] = {0.0, 3.0, -2.0};
  Simulation sim(std::move(p), Box::chute(10.0, 10.0), lammps_settings());
  sim.run(300);
  expect_matches(sim, 0,
                 {{4.2354447658027938, 0.024500049444967482, 5.0172018307300617},
                  {-0.67158188021584087, 0.83520033533809612, 0.66421066507943527},
                  {-0.0063596334312874588, -0.31798341517234596, -1.3388479748888589}});
  expect_matches(sim, 1,
                 {{5.752256904274728, -0.00043750618062091671, 4.9978497711587924},
                  {0.083947735026980108, -0.016900041917262087, -0.083026333134929409},
                  {-0.00039747708945546618, -0.20737396344827158, 0.041322001569446279}});
}

TEST(LammpsReference, BounceOffAFrozenGrainUnderTiltedGravityMatches) {
  ParticleStore p;
  p.add_sphere({5.0, 0.0, 5.0}, 1.0, 1, true);
  p.add_sphere({5.3, 0.96, 5.1}, 1.0);
  p.velocity()[1] = {0.3, -0.8, -0.2};
  p.angular_velocity()[1] = {1.0, 0.0, 4.0};
  SimulationSettings s = lammps_settings();
  s.g = 1.0;
  s.incline = testing::degrees(25.0);
  Simulation sim(std::move(p), Box::chute(10.0, 10.0), s);
  sim.run(400);
  expect_matches(sim, 1,
                 {{5.3079015636601339, 0.95694868814627487, 5.0978467955288549},
                  {0.10827830184623465, 0.55542085784227679, 0.074308132635815261},
                  {0.3731718628101689, 0.52025082585639271, 0.88382369975552599}});
  expect_matches(sim, 0, {{5.0, 0.0, 5.0}, {}, {}});  // frozen
}

}  // namespace
}  // namespace segrheo::dem
