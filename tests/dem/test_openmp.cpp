// The threaded force loop against the serial one: the same forces up to round-off, trajectories
// that agree to round-off over a short run, and the same bits on every run with the same threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "dem_scenes.hpp"
#include "segrheo/dem/checkpoint.hpp"
#include "segrheo/dem/simulation.hpp"

namespace segrheo::dem {
namespace {

SimulationSettings settings() {
  SimulationSettings s;
  s.incline = testing::degrees(25.0);
  return s;
}

// A flowing state with many contacts (554 grains at t = 3.5), saved so that each run starts from
// the same bits.
std::string flowing_state() {
  testing::ChuteScene scene = testing::tiny_chute(8.0, 10, 21);
  Simulation sim(std::move(scene.particles), scene.box, settings());
  sim.run(35000);
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  write_checkpoint(file, sim);
  return file.str();
}

Simulation restore(const std::string& bytes, int threads) {
  std::stringstream file(bytes);
  Simulation sim = read_checkpoint(file, settings());
  sim.set_threads(threads);
  return sim;
}

double max_difference(std::span<const Vec3> a, std::span<const Vec3> b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, norm(a[i] - b[i]));
  return worst;
}

double max_norm(std::span<const Vec3> a) {
  double worst = 0.0;
  for (const Vec3& v : a) worst = std::max(worst, norm(v));
  return worst;
}

TEST(OpenMP, TwoThreadsAgreeWithOneToRoundOff) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  const std::string state = flowing_state();
  Simulation serial = restore(state, 1);
  Simulation threaded = restore(state, 2);
  ASSERT_EQ(threaded.settings().threads, 2);  // set_threads overrides the restored settings
  serial.step();
  threaded.step();
  EXPECT_GT(serial.last_overlap().contacts, 150);
  EXPECT_EQ(serial.last_overlap().contacts, threaded.last_overlap().contacts);
  EXPECT_EQ(serial.threads_used(), 1);
  EXPECT_EQ(threaded.threads_used(), 2);
  const double force_error =
      max_difference(serial.particles().force(), threaded.particles().force()) /
      max_norm(serial.particles().force());
  const double torque_error =
      max_difference(serial.particles().torque(), threaded.particles().torque()) /
      max_norm(serial.particles().torque());
  serial.run(199);
  threaded.run(199);
  const double position_error =
      max_difference(serial.particles().position(), threaded.particles().position());
  const double velocity_error =
      max_difference(serial.particles().velocity(), threaded.particles().velocity());
  std::printf(
      "1 vs 2 threads: force %.1e, torque %.1e (relative, one step); after 200 steps "
      "position %.1e, velocity %.1e\n",
      force_error, torque_error, position_error, velocity_error);
  EXPECT_LT(force_error, 1e-13);
  EXPECT_LT(torque_error, 1e-13);
  EXPECT_LT(position_error, 1e-12);
  EXPECT_LT(velocity_error, 1e-9);
}

TEST(OpenMP, AGivenThreadCountIsDeterministic) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  const std::string state = flowing_state();
  Simulation a = restore(state, 2);
  Simulation b = restore(state, 2);
  a.run(300);
  b.run(300);
  EXPECT_EQ(max_difference(a.particles().position(), b.particles().position()), 0.0);
  EXPECT_EQ(max_difference(a.particles().velocity(), b.particles().velocity()), 0.0);
  EXPECT_EQ(max_difference(a.particles().torque(), b.particles().torque()), 0.0);
}

}  // namespace
}  // namespace segrheo::dem
