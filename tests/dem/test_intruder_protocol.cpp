// The intruder protocol on a tiny chute: the hold keeps the intruders at the
// tether height and apart, the release gives them the masses in turn, the track records the
// frames asked for, the profile and the diffusivity are measured; and a run split at a cycle
// boundary by a checkpoint gives the same trajectories as the uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "segrheo/dem/io/checkpoint.hpp"
#include "segrheo/dem/protocol/intruder_hold.hpp"
#include "segrheo/dem/protocol/intruder_protocol.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"

namespace segrheo::dem {
namespace {

TEST(IntruderHold, TetherAndRepulsionForces) {
  ParticleStore p;
  p.add_sphere({1.0, 3.0, 1.0}, 2.0);
  p.add_sphere({4.0, 5.0, 1.0}, 2.0);  // 3.6 apart, in the x-y plane
  p.add_sphere({9.5, 5.0, 1.0}, 2.0);  // 8.5 from the first in x: 1.5 across the periodic boundary
  const Box box = Box::chute(10.0, 10.0);
  IntruderHold hold({0, 1, 2}, {4.0, 10.0, 3.0, 2.0});
  p.clear_forces();
  hold(p, box);
  // Pair (0, 1): |r| = sqrt(13) > R = 3, no push. Pair (0, 2): r_02 = (1.5, -2, 0), |r| = 2.5,
  // push 2 (3 - 2.5) = 1 along r_02 / 2.5 on 0. Pair (1, 2): r_12 = (4.5, 0, 0), none.
  EXPECT_NEAR(p.force()[0].x, 1.0 * 1.5 / 2.5, 1e-14);
  EXPECT_NEAR(p.force()[0].y, -10.0 * (3.0 - 4.0) + 1.0 * (-2.0) / 2.5, 1e-14);
  EXPECT_NEAR(p.force()[2].x, -1.0 * 1.5 / 2.5, 1e-14);
  EXPECT_NEAR(p.force()[2].y, -10.0 * (5.0 - 4.0) + 1.0 * 2.0 / 2.5, 1e-14);
  EXPECT_NEAR(p.force()[1].x, 0.0, 1e-14);
  EXPECT_NEAR(p.force()[1].y, -10.0, 1e-14);
  EXPECT_THROW(IntruderHold({}, {}), std::invalid_argument);
  EXPECT_THROW(IntruderHold({0}, {4.0, -1.0, 3.0, 2.0}), std::invalid_argument);
}

ChuteSceneSettings tiny_scene() {
  ChuteSceneSettings s;
  s.lx = 8.0;
  s.lz = 8.0;
  s.depth = 7.0;
  s.seed = 11;
  s.intruder_heights = {3.5, 3.5};
  s.intruder_ratio = 2.0;
  s.lattice_spacing = 1.05;  // a denser start than the default, so the tiny layer settles sooner
  s.jitter = 0.02;
  return s;
}

IntruderProtocolSettings tiny_protocol() {
  IntruderProtocolSettings s;
  s.start_time = 1.0;
  s.tether_height = 3.5;
  s.repulsion_range = 4.0;
  s.tether_stiffness = 50.0;  // the tiny layer is barely fluid: hold harder than the default
  s.masses = {4.0, 16.0};
  s.start_hold_time = 4.0;
  s.hold_time = 1.0;
  s.ke_window = 0.25;
  s.ke_sample_interval = 0.05;
  s.ke_tolerance = 0.5;  // the tiny flow only has to roughly settle
  s.max_hold_time = 50.0;
  s.track_time = 1.0;
  s.sample_interval = 0.1;
  s.profile_interval = 0.25;
  s.msd_time = 0.5;
  s.msd_interval = 0.05;
  s.msd_fit_from = 0.1;
  return s;
}

TEST(IntruderProtocol, HoldReleaseAndTrack) {
  auto scene = make_chute_scene(tiny_scene());
  IntruderProtocol protocol(scene.simulation, scene.intruders, scene.base_top, tiny_protocol());
  protocol.start_up();
  EXPECT_NEAR(scene.simulation.settings().incline, 25.0 * std::numbers::pi / 180.0, 1e-15);
  for (int cycle = 0; cycle < 2; ++cycle) {
    const CycleRecord r = protocol.run_cycle(cycle);
    EXPECT_EQ(r.cycle, cycle);
    EXPECT_GE(r.hold_duration, cycle == 0 ? 4.0 - 1e-9 : 1.0 - 1e-9);
    ASSERT_EQ(r.trajectories.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const IntruderTrajectory& tr = r.trajectories[k];
      // Masses in turn: intruder k gets masses[(k + cycle) % 2].
      EXPECT_DOUBLE_EQ(tr.mass, (k + static_cast<std::size_t>(cycle)) % 2 == 0 ? 4.0 : 16.0);
      EXPECT_DOUBLE_EQ(tr.diameter, 2.0);
      ASSERT_EQ(tr.t.size(), 11u);
      EXPECT_DOUBLE_EQ(tr.t.front(), 0.0);
      EXPECT_NEAR(tr.t.back(), 1.0, 1e-12);
      // Held at the tether: k_t = 50 against a buoyancy imbalance of a few m_S g.
      EXPECT_NEAR(tr.y.front(), 3.5, 0.75);
    }
    ASSERT_GT(r.profile.y.size(), 4u);
    EXPECT_GT(r.profile.phi[3], 0.4);
    EXPECT_LT(r.profile.phi[3], 0.7);
    EXPECT_GT(r.profile.u.back(), r.profile.u[1]);  // it flows, faster at the top
    EXPECT_GT(r.msd_tracked, 10u);
    EXPECT_GT(r.msd_diffusion, 0.0);
  }
  // After the release the hold forces are off: a grain's force is contacts and gravity only,
  // which the masses enter only through gravity (checked: the masses were set).
  const ParticleStore& grains = scene.simulation.particles();
  EXPECT_DOUBLE_EQ(grains.mass()[grains.index_of(scene.intruders[0])], 16.0);
}

TEST(IntruderProtocol, ResumedRunGivesTheSameTrajectories) {
  auto whole = make_chute_scene(tiny_scene());
  IntruderProtocolSettings settings = tiny_protocol();
  settings.start_hold_time = 0.5;
  IntruderProtocol a(whole.simulation, whole.intruders, whole.base_top, settings);
  a.start_up();
  (void)a.run_cycle(0);
  std::stringstream checkpoint;
  write_checkpoint(checkpoint, whole.simulation);
  const CycleRecord uninterrupted = a.run_cycle(1);

  Simulation resumed = read_checkpoint(checkpoint, whole.simulation.settings());
  IntruderProtocol b(resumed, whole.intruders, whole.base_top, settings);
  const CycleRecord again = b.run_cycle(1);
  ASSERT_EQ(again.trajectories.size(), uninterrupted.trajectories.size());
  for (std::size_t k = 0; k < again.trajectories.size(); ++k) {
    EXPECT_EQ(again.trajectories[k].y, uninterrupted.trajectories[k].y);  // bit for bit
  }
  EXPECT_EQ(again.profile.stress_yy, uninterrupted.profile.stress_yy);
  EXPECT_EQ(again.msd_diffusion, uninterrupted.msd_diffusion);
}

TEST(IntruderProtocol, RejectsBadSettings) {
  auto scene = make_chute_scene(tiny_scene());
  IntruderProtocolSettings s = tiny_protocol();
  s.masses.clear();
  EXPECT_THROW(IntruderProtocol(scene.simulation, scene.intruders, scene.base_top, s),
               std::invalid_argument);
  s = tiny_protocol();
  s.sample_interval = 0.12345;  // not a whole number of steps
  EXPECT_THROW(IntruderProtocol(scene.simulation, scene.intruders, scene.base_top, s),
               std::invalid_argument);
  s = tiny_protocol();
  EXPECT_THROW(IntruderProtocol(scene.simulation, {0}, scene.base_top, s),  // a base grain
               std::invalid_argument);
}

}  // namespace
}  // namespace segrheo::dem
