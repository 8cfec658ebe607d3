// TrajectoryRecorder and the mean-square-displacement estimate of b: on synthetic random walks of
// known D and drift, and on grains of a simulation moving rigidly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "segrheo/dem/measure/diffusivity.hpp"
#include "segrheo/dem/measure/trajectory_recorder.hpp"

namespace segrheo::dem {
namespace {

// n walkers, y_{f+1} = y_f + v dt + sqrt(2 D dt) xi: MSD = 2 D tau + (v tau)^2, mean drift v t.
TrajectoryRecorder random_walks(std::size_t n, std::size_t frames, double dt, double diffusion,
                                double drift, std::uint64_t seed) {
  std::vector<std::size_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = k;
  TrajectoryRecorder recorder(ids);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = 10.0 + 0.01 * static_cast<double>(k);
  for (std::size_t f = 0; f < frames; ++f) {
    recorder.record(static_cast<double>(f) * dt, y);
    for (double& yk : y) yk += drift * dt + std::sqrt(2.0 * diffusion * dt) * gauss(rng);
  }
  return recorder;
}

TEST(Diffusivity, RecoversTheDiffusionCoefficientOfRandomWalksAndB) {
  const double diffusion = 0.05, gammadot = 1.25;
  const TrajectoryRecorder walks = random_walks(400, 401, 0.1, diffusion, 0.0, 17);
  const MeanSquareDisplacement msd = mean_square_displacement(walks, 20);
  ASSERT_EQ(msd.msd.size(), 20U);
  EXPECT_DOUBLE_EQ(msd.lag_times[19], 2.0);
  const double d = diffusion_coefficient(msd);
  const double b = diffusivity_constant(d, 1.0, gammadot);
  std::printf(
      "random walks, D = %.3f: MSD(0.1) = %.5f (2 D tau = %.5f), fitted D = %.5f, "
      "b = %.5f (exact %.5f)\n",
      diffusion, msd.msd[0], 2.0 * diffusion * 0.1, d, b, diffusion / gammadot);
  EXPECT_NEAR(d, diffusion, 0.04 * diffusion);
  EXPECT_NEAR(b, diffusion / gammadot, 0.04 * diffusion / gammadot);
  EXPECT_THROW(mean_square_displacement(walks, 401), std::invalid_argument);
  EXPECT_THROW(diffusivity_constant(d, 1.0, 0.0), std::invalid_argument);
}

TEST(Diffusivity, MeanTrajectorySlopeIsTheDriftVelocity) {
  const TrajectoryRecorder walks = random_walks(90, 501, 0.1, 0.01, -0.02, 5);
  const std::vector<double> mean = walks.mean_displacement();
  EXPECT_EQ(mean.front(), 0.0);
  const double v = walks.mean_velocity();
  // The mean of 90 walks is a walk with D / 90; its fitted slope over T = 50 scatters by about
  // sqrt(2 (D / 90) / T) = 0.002.
  std::printf("drifting walks: mean velocity %.5f (drift -0.02)\n", v);
  EXPECT_NEAR(v, -0.02, 0.005);
  TrajectoryRecorder recorder({0, 1});
  EXPECT_THROW(recorder.record(0.0, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(recorder.mean_velocity()), std::logic_error);
}

TEST(Diffusivity, RecordsTheGrainsOfASimulation) {
  ParticleStore p;
  for (int k = 0; k < 4; ++k) {
    const std::size_t i = p.add_sphere({0.5 + 1.5 * k, 2.0 + k, 0.5}, 1.0);
    p.velocity()[i] = {0.1, 0.3, 0.0};
  }
  SimulationSettings s;
  s.g = 0.0;
  Simulation sim(std::move(p), Box::chute(8.0, 4.0), s);
  TrajectoryRecorder recorder({1, 3});
  for (int f = 0; f < 5; ++f) {
    recorder.record(sim);
    sim.run(1000);
  }
  ASSERT_EQ(recorder.frames(), 5U);
  EXPECT_NEAR(recorder.y(4, 1),
              sim.particles().position()[sim.particles().index_of(3)].y - 0.3 * 0.1, 1e-12);
  EXPECT_NEAR(recorder.mean_velocity(), 0.3, 1e-12);
  const MeanSquareDisplacement msd = mean_square_displacement(recorder, 2);
  EXPECT_NEAR(msd.msd[1], 0.06 * 0.06, 1e-12);  // ballistic: (v tau)^2
  TrajectoryRecorder missing({9});
  EXPECT_THROW(missing.record(sim), std::out_of_range);
}

}  // namespace
}  // namespace segrheo::dem
