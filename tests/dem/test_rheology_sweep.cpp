// The rheology sweep on a tiny chute: each incline settles and gives a depth
// profile whose bulk friction is about tan(theta) (the momentum balance of a steady chute flow),
// steeper inclines flow faster, and the bulk bins become (I, mu, phi) points.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "segrheo/dem/protocol/rheology_sweep.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"

namespace segrheo::dem {
namespace {

TEST(RheologySweep, InclinesGiveBulkFrictionNearTanTheta) {
  ChuteSceneSettings scene;
  scene.lx = 6.0;
  scene.lz = 6.0;
  scene.depth = 8.0;
  scene.seed = 4;
  scene.lattice_spacing = 1.05;
  scene.jitter = 0.02;
  scene.incline_degrees = 30.0;
  auto built = make_chute_scene(scene);
  RheologySweepSettings s;
  s.inclines_degrees = {30.0, 27.0, 24.0};
  s.start_time = 1.0;
  s.settle_time = 2.0;
  s.ke_window = 0.5;
  s.ke_sample_interval = 0.05;
  s.ke_tolerance = 0.5;  // the tiny layer only roughly settles in the time given
  s.average_time = 1.0;
  s.profile_interval = 0.1;
  s.exclude_base = 1.5;
  s.exclude_surface = 2.0;
  RheologySweep sweep(built.simulation, built.base_top, s);
  std::vector<CycleRecord> records;
  for (int k = 0; k < 3; ++k) {
    records.push_back(sweep.run_incline(k));
    EXPECT_NEAR(built.simulation.settings().incline,
                s.inclines_degrees[k] * std::numbers::pi / 180.0, 1e-15);
    EXPECT_GE(records.back().hold_duration, 2.0 - 1e-9);
    ASSERT_GT(records.back().profile.y.size(), 5u);
  }
  // Steeper is faster: the kinetic energy per grain falls with the incline.
  EXPECT_GT(records[0].kinetic_energy, records[2].kinetic_energy);
  const auto points = rheology_points(records, s);
  ASSERT_GE(points.size(), 3u);
  for (const auto& p : points) {
    EXPECT_GT(p.packing_fraction, 0.4);
    EXPECT_LT(p.packing_fraction, 0.66);
    EXPECT_GT(p.inertial_number, 0.0);
    EXPECT_GT(p.friction, std::tan(23.0 * std::numbers::pi / 180.0) - 0.15);
    EXPECT_LT(p.friction, std::tan(30.0 * std::numbers::pi / 180.0) + 0.15);
  }
}

TEST(RheologySweep, RejectsNoInclines) {
  ChuteSceneSettings scene;
  scene.lx = 6.0;
  scene.lz = 6.0;
  scene.depth = 4.0;
  auto built = make_chute_scene(scene);
  RheologySweepSettings s;
  s.inclines_degrees.clear();
  EXPECT_THROW(RheologySweep(built.simulation, built.base_top, s), std::invalid_argument);
}

}  // namespace
}  // namespace segrheo::dem
