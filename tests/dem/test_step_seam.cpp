// close_and_open_step (step_seam.hpp): the one pass between two steps gives the bits of the
// separate passes it replaces (gravity, VV2, VV1, the rebuild test, cleared forces), on mobile
// and frozen grains of two sizes, on ranges and on all grains, with and without its prefetches;
// and it asks for a rebuild when, and only when, a grain of its range has moved more than skin/2
// or is not finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/cell_list.hpp"
#include "segrheo/dem/engine/gravity.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/particle_store.hpp"
#include "segrheo/dem/engine/step_seam.hpp"
#include "segrheo/dem/engine/velocity_verlet.hpp"

namespace segrheo::dem {
namespace {

// 60 grains (every fifth frozen, every third large) with random velocities, spins, forces and
// torques, and a list built at their positions.
struct Scene {
  ParticleStore particles;
  NeighbourList list{0.2};
};

Scene scene(unsigned seed) {
  Scene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const Vec3 x{4.5 + 4.0 * u(rng), 5.0 + 4.0 * u(rng), 4.5 + 4.0 * u(rng)};
    s.particles.add_sphere(x, i % 3 == 0 ? 2.0 : 1.0, i % 3 == 0 ? 1 : 0, i % 5 == 0);
  }
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    if (s.particles.frozen()[i] == 0) {
      s.particles.velocity()[i] = {u(rng), u(rng), u(rng)};
      s.particles.angular_velocity()[i] = {u(rng), u(rng), u(rng)};
    }
    s.particles.force()[i] = {100.0 * u(rng), 100.0 * u(rng), 100.0 * u(rng)};
    s.particles.torque()[i] = {10.0 * u(rng), 10.0 * u(rng), 10.0 * u(rng)};
  }
  CellList cells;
  s.list.build(s.particles, Box::chute(9.0, 9.0), cells);
  return s;
}

void expect_same_bits(const ParticleStore& a, const ParticleStore& b) {
  ASSERT_EQ(a.size(), b.size());
  const auto same = [](const Vec3& p, const Vec3& q) {
    return p.x == q.x && p.y == q.y && p.z == q.z;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same(a.position()[i], b.position()[i])) << "position of grain " << i;
    EXPECT_TRUE(same(a.velocity()[i], b.velocity()[i])) << "velocity of grain " << i;
    EXPECT_TRUE(same(a.angular_velocity()[i], b.angular_velocity()[i])) << "spin of grain " << i;
    EXPECT_TRUE(same(a.force()[i], b.force()[i])) << "force of grain " << i;
    EXPECT_TRUE(same(a.torque()[i], b.torque()[i])) << "torque of grain " << i;
  }
}

TEST(StepSeam, GivesTheBitsOfTheSeparatePasses) {
  const Gravity gravity = Gravity::from_degrees(25.0);
  const VelocityVerlet integrator(1e-3);
  // With lines_elsewhere the loop prefetches 8 grains ahead of itself: the last range is shorter.
  for (const auto& [begin, end] : {std::pair<std::size_t, std::size_t>{0, 60}, {7, 41}, {50, 55}}) {
    for (const bool lines_elsewhere : {false, true}) {
      Scene separate = scene(3);
      Scene fused = scene(3);
      ParticleStore& p = separate.particles;
      gravity.add(p, begin, end);
      integrator.final_integrate(p, begin, end);
      integrator.initial_integrate(p, begin, end);
      const bool moved = separate.list.needs_rebuild(p.position(), begin, end);
      p.clear_forces(begin, end);
      EXPECT_EQ(close_and_open_step(fused.particles, begin, end, gravity, integrator, fused.list,
                                    lines_elsewhere),
                moved);
      expect_same_bits(separate.particles, fused.particles);
    }
  }
}

TEST(StepSeam, AsksForARebuildOnlyWhenAGrainOfItsRangeMovedHalfTheSkin) {
  const Gravity gravity = Gravity::from_degrees(25.0);
  const VelocityVerlet integrator(1e-6);  // drifts of about 1e-6: far below skin/2 = 0.1
  Scene s = scene(5);
  const std::size_t mobile = 1;  // not a multiple of 5: not frozen
  ASSERT_EQ(s.particles.frozen()[mobile], 0);
  EXPECT_FALSE(close_and_open_step(s.particles, 0, 60, gravity, integrator, s.list));
  s.particles.position()[mobile].y += 0.1001;
  EXPECT_TRUE(close_and_open_step(s.particles, 0, 60, gravity, integrator, s.list));
  EXPECT_FALSE(close_and_open_step(s.particles, 2, 60, gravity, integrator, s.list));
  s.particles.position()[mobile].y = std::nan("");
  EXPECT_TRUE(close_and_open_step(s.particles, 0, 2, gravity, integrator, s.list));
}

}  // namespace
}  // namespace segrheo::dem
