// A tiny chute: a few hundred grains on a frozen bumpy base, tilted to 25 degrees, must start to
// flow (the mean downslope velocity grows) without blowing up. Prints the throughput. And the
// blow-up detector: an overlap too deep or a NaN stops the run, naming the step and the grains.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/blow_up_error.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {
namespace {

double mean_downslope_velocity(const Simulation& sim) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    if (sim.particles().frozen()[i] != 0) continue;
    sum += sim.particles().velocity()[i].x;
    ++n;
  }
  return sum / n;
}

// From a loose lattice released at 25 degrees: the layer collapses onto the base by t ~ 3.5
// (contacts everywhere), and from then on a layer ~10 d thick flows and keeps accelerating.
TEST(TinyChute, FlowsDownA25DegreeInclineWithoutBlowingUp) {
  testing::ChuteScene scene = testing::tiny_chute(8.0, 10, 42);
  SimulationSettings s;
  s.incline = testing::degrees(25.0);
  Simulation sim(std::move(scene.particles), scene.box, s);
  const std::size_t n = sim.particles().size();
  const std::size_t mobile = sim.particles().mobile_count();

  sim.run(40000);  // t = 4: collapsed, sheared
  const double u_early = mean_downslope_velocity(sim);
  const int contacts_early = sim.last_overlap().contacts;
  const std::int64_t builds_early = sim.neighbours().builds();
  double deepest = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 20000; ++i) {  // to t = 6
    sim.step();
    deepest = std::max(deepest, sim.last_overlap().deepest);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double u_late = mean_downslope_velocity(sim);

  double y_max = 0.0;
  for (const Vec3& x : sim.particles().position()) y_max = std::max(y_max, x.y);
  std::printf(
      "tiny chute: %zu grains (%zu mobile) at 25 deg; flowing from t = 4 to 6 (%d contacts "
      "at t = 4): 20000 steps in %.2f s = %.3g particle-steps/s (one thread), "
      "%lld list builds; mean u_x %.4f at t = 4, %.4f at t = 6; deepest overlap %.2e of "
      "r_i + r_j; top grain at y = %.2f\n",
      n, mobile, contacts_early, seconds, static_cast<double>(n) * 20000.0 / seconds,
      static_cast<long long>(sim.neighbours().builds() - builds_early), u_early, u_late, deepest,
      y_max);
  EXPECT_GT(contacts_early, static_cast<int>(mobile) / 2);  // a dense layer, not a gas
  EXPECT_GT(u_early, 0.1);
  EXPECT_GT(u_late, u_early + 0.03);  // still accelerating
  EXPECT_LT(deepest, 0.01);
  EXPECT_LT(y_max, 20.0);  // nothing was shot out of the layer
}

// On one thread and on two (the threaded run stops every thread at the failing step and throws
// the same error after its parallel region).
class BlowUp : public ::testing::TestWithParam<int> {};

TEST_P(BlowUp, AnOverlapTooDeepStopsTheRunNamingTheStepAndTheGrains) {
  // An impact at 50 d_S / t_S (a flow's collisions are ~1): the peak overlap would be
  // v sqrt(m_eff / k_n) = 0.079 of r_i + r_j.
  SimulationSettings s;
  s.g = 0.0;
  s.threads = GetParam();
  Simulation sim(testing::colliding_pair(1.0, 1.0, 50.0, 0.0, 0.01), testing::open_box(), s);
  try {
    sim.run(100);
    FAIL() << "no blow-up detected";
  } catch (const BlowUpError& e) {
    // Contact at step 2 (gap 0.01 at 50), 0.05 of r_i + r_j about 10 steps later, a little more
    // as the spring slows the grains; the same on every thread count.
    EXPECT_EQ(e.step(), 14);
    EXPECT_EQ(e.particle(), 0);
    EXPECT_EQ(e.partner(), 1);
    const std::string what = e.what();
    EXPECT_NE(what.find("at step " + std::to_string(e.step())), std::string::npos) << what;
    EXPECT_NE(what.find("particles 0 and 1"), std::string::npos) << what;
  }
}

TEST_P(BlowUp, ANonFiniteVelocityStopsTheRunNamingTheStepAndTheGrain) {
  testing::ChuteScene scene = testing::tiny_chute(6.0, 2, 3);
  SimulationSettings s;
  s.threads = GetParam();
  Simulation sim(std::move(scene.particles), scene.box, s);
  sim.run(10);
  sim.particles().velocity()[50].y = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.run(10);
    FAIL() << "no blow-up detected";
  } catch (const BlowUpError& e) {
    EXPECT_EQ(e.step(), 11);
    EXPECT_EQ(e.particle(), 50);
    EXPECT_EQ(e.partner(), -1);
    EXPECT_NE(std::string(e.what()).find("particle 50"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, BlowUp, ::testing::Values(1, 2));

}  // namespace
}  // namespace segrheo::dem
