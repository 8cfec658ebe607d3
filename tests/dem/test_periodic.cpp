// Periodic images: a colliding pair that straddles the x boundary (or the x-z corner) of the chute
// box behaves exactly like the same pair in the interior, to round-off. (The positions differ in
// their last bits after wrapping, ~1e-15, and the stiff contact amplifies that to ~1e-11 in the
// angular velocities over one collision: hence the 1e-10 bound on states of order 1-10.)
#include <gtest/gtest.h>

#include <cmath>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {
namespace {

// An oblique collision with friction, damping and spin, of a small and a large grain, along the
// direction `axis` (normalised here), centred at `centre`, for 300 steps (the contact lasts ~60).
std::vector<std::array<Vec3, 4>> trajectory(const Vec3& centre, Vec3 axis) {
  axis = axis * (1.0 / norm(axis));
  ParticleStore p;
  const double gap = 1e-3, radius_sum = 1.5;
  p.add_sphere(centre - 0.5 * (radius_sum + gap) * axis, 1.0);
  p.add_sphere(centre + 0.5 * (radius_sum + gap) * axis, 2.0);
  p.velocity()[0] = 0.8 * axis + Vec3{0.0, 0.7, 0.0};
  p.velocity()[1] = -0.1 * axis;
  p.angular_velocity()[0] = {0.0, 3.0, -2.0};
  SimulationSettings s;
  s.g = 0.0;
  Simulation sim(std::move(p), Box::chute(10.0, 10.0), s);
  std::vector<std::array<Vec3, 4>> out;
  for (int i = 0; i < 300; ++i) {
    sim.step();
    const auto& q = sim.particles();
    out.push_back({sim.box().minimum_image(q.position()[0] - q.position()[1]), q.velocity()[0],
                   q.angular_velocity()[0], q.angular_velocity()[1]});
  }
  return out;
}

double max_difference(const std::vector<std::array<Vec3, 4>>& a,
                      const std::vector<std::array<Vec3, 4>>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t q = 0; q < 4; ++q) worst = std::max(worst, norm(a[i][q] - b[i][q]));
  }
  return worst;
}

TEST(PeriodicImages, PairAcrossTheXBoundaryMatchesThePairInTheInterior) {
  const auto interior = trajectory({5.0, 3.0, 5.0}, {1.0, 0.0, 0.0});
  const auto across_x = trajectory({0.0, 3.0, 5.0}, {1.0, 0.0, 0.0});
  const auto across_x_high = trajectory({10.0, 3.0, 5.0}, {1.0, 0.0, 0.0});
  const double moved = norm(interior.front()[1] - interior.back()[1]);
  EXPECT_GT(moved, 0.1);  // the collision did change the velocity
  EXPECT_LT(max_difference(interior, across_x), 1e-10);
  EXPECT_LT(max_difference(interior, across_x_high), 1e-10);
}

TEST(PeriodicImages, PairAcrossTheCornerMatchesThePairInTheInterior) {
  const auto interior = trajectory({5.0, 3.0, 5.0}, {1.0, 0.0, 1.0});
  const auto corner = trajectory({0.0, 3.0, 0.0}, {1.0, 0.0, 1.0});
  EXPECT_LT(max_difference(interior, corner), 1e-10);
}

}  // namespace
}  // namespace segrheo::dem
