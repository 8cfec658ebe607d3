// Threaded runs (Simulation::run with threads > 1: one parallel region, the list built by all
// threads, ForceBlocks split by the threads' speeds) against serial ones: the same bits as one
// thread over runs with list rebuilds and with an external force, the same list as a serial
// build, and the same bits on every run however the run is split into pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <vector>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/cell_list.hpp"
#include "segrheo/dem/engine/force_blocks.hpp"
#include "segrheo/dem/engine/simulation.hpp"
#include "segrheo/dem/io/checkpoint.hpp"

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

TEST(OpenMP, TwoAndThreeThreadsGiveTheBitsOfOne) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  // Every grain's force terms are added in the serial loop's order whatever the split of the rows
  // (contact_forces.hpp), and the split follows the threads' measured speeds: the same bits
  // however the machine runs.
  const std::string state = flowing_state();
  Simulation serial = restore(state, 1);
  Simulation two = restore(state, 2);
  Simulation three = restore(state, 3);
  ASSERT_EQ(two.settings().threads, 2);  // set_threads overrides the restored settings
  serial.step();
  two.step();
  three.step();
  EXPECT_GT(serial.last_overlap().contacts, 150);
  EXPECT_EQ(serial.last_overlap().contacts, two.last_overlap().contacts);
  EXPECT_EQ(serial.threads_used(), 1);
  EXPECT_EQ(two.threads_used(), 2);
  EXPECT_EQ(max_difference(serial.particles().force(), two.particles().force()), 0.0);
  EXPECT_EQ(max_difference(serial.particles().torque(), two.particles().torque()), 0.0);
  const std::int64_t builds = serial.neighbours().builds();
  serial.run(1999);
  two.run(1999);
  three.run(1999);
  EXPECT_GT(serial.neighbours().builds(), builds + 1);  // the comparison spans list rebuilds
  for (const Simulation* threaded : {&two, &three}) {
    EXPECT_EQ(threaded->neighbours().builds(), serial.neighbours().builds());
    EXPECT_EQ(max_difference(serial.particles().position(), threaded->particles().position()), 0.0);
    EXPECT_EQ(max_difference(serial.particles().velocity(), threaded->particles().velocity()), 0.0);
    EXPECT_EQ(max_difference(serial.particles().angular_velocity(),
                             threaded->particles().angular_velocity()),
              0.0);
    EXPECT_EQ(max_difference(serial.particles().force(), threaded->particles().force()), 0.0);
    EXPECT_EQ(max_difference(serial.history().shear(), threaded->history().shear()), 0.0);
  }
  std::printf("1 vs 2 and 3 threads over 2000 steps, %lld list builds: the same bits\n",
              static_cast<long long>(serial.neighbours().builds() - builds));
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

TEST(OpenMP, ARunSplitIntoPiecesGivesTheSameBits) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  // The protocols run between samples (one parallel region per piece): the pieces must not matter.
  const std::string state = flowing_state();
  Simulation whole = restore(state, 2);
  Simulation pieces = restore(state, 2);
  const std::int64_t builds = whole.neighbours().builds();
  whole.run(1500);
  for (int k = 0; k < 6; ++k) pieces.run(250);
  EXPECT_GT(whole.neighbours().builds(), builds + 1);
  EXPECT_EQ(max_difference(whole.particles().position(), pieces.particles().position()), 0.0);
  EXPECT_EQ(max_difference(whole.particles().velocity(), pieces.particles().velocity()), 0.0);
  EXPECT_EQ(
      max_difference(whole.particles().angular_velocity(), pieces.particles().angular_velocity()),
      0.0);
}

TEST(OpenMP, TheThreadsBuildTheListASerialBuildGives) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  const std::string state = flowing_state();
  Simulation threaded = restore(state, 2);
  const std::int64_t builds = threaded.neighbours().builds();
  while (threaded.neighbours().builds() == builds) threaded.run(10);
  // A serial build at the positions the threads built at (the list's reference positions).
  const NeighbourList& built = threaded.neighbours();
  ParticleStore at_build = threaded.particles();
  std::copy(built.reference_positions().begin(), built.reference_positions().end(),
            at_build.position().begin());
  NeighbourList serial(built.skin());
  CellList cells;
  serial.build(at_build, threaded.box(), cells);
  ASSERT_GT(serial.pairs(), 1000u);
  EXPECT_TRUE(std::ranges::equal(serial.offsets(), built.offsets()));
  EXPECT_TRUE(std::ranges::equal(serial.partners(), built.partners()));
  EXPECT_TRUE(std::ranges::equal(serial.touching(), built.touching()));
  // The history was carried over: touching pairs kept a shear, as in the serial run.
  EXPECT_GT(threaded.history().nonzero_entries(), 100u);
}

TEST(OpenMP, TwoThreadsOnGrainsUnsortedInSpaceGiveTheBitsOfOne) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  // Grains shuffled in memory and never sorted back: block 0's pairs then reach most of block 1,
  // and two threads take the chunked step, where the second adds its own border terms and marks
  // them added before the first takes over its grains (threaded_run.hpp).
  const std::string state = flowing_state();
  const Simulation flowing = restore(state, 1);
  ParticleStore shuffled = flowing.particles();
  std::vector<std::size_t> order(shuffled.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = (k * 337) % order.size();
  ASSERT_EQ(std::gcd(order.size(), std::size_t{337}), 1u);  // a permutation
  shuffled.permute(order);
  SimulationSettings unsorted = settings();
  unsorted.sort_every = 0;
  Simulation serial(shuffled, flowing.box(), unsorted);
  Simulation two(shuffled, flowing.box(), unsorted);
  two.set_threads(2);
  ForceBlocks blocks;
  blocks.plan(two.neighbours(), two.particles().radius(), two.box(), 2);
  const std::size_t r1 = blocks.rows(1).first;
  const std::size_t d1 = blocks.direct_from(1);
  ASSERT_GT(2 * (d1 - r1), shuffled.size() - r1);  // the border layer is most of block 1
  const std::int64_t builds = serial.neighbours().builds();
  serial.run(1500);
  two.run(1500);
  EXPECT_EQ(two.threads_used(), 2);
  EXPECT_GT(serial.neighbours().builds(), builds + 1);
  EXPECT_EQ(max_difference(serial.particles().position(), two.particles().position()), 0.0);
  EXPECT_EQ(max_difference(serial.particles().velocity(), two.particles().velocity()), 0.0);
  EXPECT_EQ(
      max_difference(serial.particles().angular_velocity(), two.particles().angular_velocity()),
      0.0);
  EXPECT_EQ(max_difference(serial.history().shear(), two.history().shear()), 0.0);
}

TEST(OpenMP, AnExternalForceActsAsOnOneThread) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  const std::string state = flowing_state();
  // A pull up the slope on grain 100 (applied by one thread between the contacts and the kick).
  const auto pull = [](ParticleStore& p, const Box&) { p.force()[100] += Vec3{-3.0, 0.0, 0.0}; };
  Simulation serial = restore(state, 1);
  Simulation threaded = restore(state, 2);
  Simulation free_run = restore(state, 2);
  serial.set_external_force(pull);
  threaded.set_external_force(pull);
  serial.run(300);
  threaded.run(300);
  free_run.run(300);
  const double pulled = threaded.particles().velocity()[100].x;
  const double unpulled = free_run.particles().velocity()[100].x;
  // 3 m_S g for 0.03 time units would take 0.09 off u_x of a free grain; its contacts take part.
  EXPECT_LT(pulled, unpulled - 0.02);
  EXPECT_EQ(max_difference(serial.particles().position(), threaded.particles().position()), 0.0);
  EXPECT_EQ(max_difference(serial.particles().velocity(), threaded.particles().velocity()), 0.0);
}

TEST(ForceBlocks, SplitTheRowsIntoContiguousBlocksOfAboutEqualWork) {
  const std::string state = flowing_state();
  Simulation sim = restore(state, 1);
  const std::int64_t restored_builds = sim.neighbours().builds();
  while (sim.neighbours().builds() == restored_builds) sim.run(10);  // a list with its counts
  const NeighbourList& list = sim.neighbours();
  ASSERT_EQ(list.touching().size(), list.rows());
  for (const int threads : {1, 2, 3, 7}) {
    ForceBlocks blocks;
    blocks.plan(list, sim.particles().radius(), sim.box(), threads);
    ASSERT_EQ(blocks.blocks(), threads);
    EXPECT_TRUE(blocks.planned_for(list, threads));
    EXPECT_FALSE(blocks.planned_for(list, threads + 1));
    EXPECT_EQ(blocks.rows(0).first, 0u);
    EXPECT_EQ(blocks.rows(threads - 1).second, list.rows());
    double total = 0.0, widest_row = 0.0;
    std::vector<double> work;
    for (int b = 0; b < threads; ++b) {
      const auto [first, last] = blocks.rows(b);
      if (b > 0) {
        EXPECT_EQ(first, blocks.rows(b - 1).second);
      }
      double w = 0.0;
      for (std::size_t i = first; i < last; ++i) {
        const double row = list.offsets()[i + 1] - list.offsets()[i] +
                           ForceBlocks::kTouchingWeight * list.touching()[i];
        w += row;
        widest_row = std::max(widest_row, row);
      }
      work.push_back(w);
      total += w;
    }
    // Each cut falls within one row of where equal shares would put it.
    for (const double w : work) EXPECT_NEAR(w, total / threads, widest_row);
    EXPECT_LT(widest_row, 0.1 * total / 7);
    // direct_from(b) is the farthest reach (row or partner, plus one) of the blocks before b:
    // below it a block shares grains with earlier ones, from it on it writes alone.
    std::size_t reach = 0;
    for (int b = 0; b < threads; ++b) {
      EXPECT_EQ(blocks.direct_from(b), reach) << threads << " threads, block " << b;
      const auto [first, last] = blocks.rows(b);
      for (std::size_t i = first; i < last; ++i) {
        reach = std::max(reach, i + 1);
        for (auto k = static_cast<std::size_t>(list.offsets()[i]);
             k < static_cast<std::size_t>(list.offsets()[i + 1]); ++k) {
          reach = std::max(reach, static_cast<std::size_t>(list.partners()[k]) + 1);
        }
      }
    }
    if (threads == 2) {
      // Speeds move the border: a thread three times as fast gets three quarters of the work,
      // and direct_from follows.
      ForceBlocks moved = blocks;
      moved.split(std::vector<double>{1.0, 3.0});
      const auto [first, last] = moved.rows(0);
      EXPECT_EQ(first, 0u);
      EXPECT_EQ(moved.rows(1).first, last);
      EXPECT_EQ(moved.rows(1).second, list.rows());
      EXPECT_NEAR(moved.work(first, last), 0.25 * total, widest_row);
      std::size_t moved_reach = 0;
      for (std::size_t i = first; i < last; ++i) {
        moved_reach = std::max(moved_reach, i + 1);
        if (list.offsets()[i + 1] > list.offsets()[i]) {
          const auto k = static_cast<std::size_t>(list.offsets()[i + 1] - 1);
          moved_reach = std::max(moved_reach, static_cast<std::size_t>(list.partners()[k]) + 1);
        }
      }
      EXPECT_EQ(moved.direct_from(1), moved_reach);
      // The shared stretch is a border layer, not the whole block (the rows are sorted in space;
      // with more threads this scene's blocks are only a few layers thick).
      EXPECT_GT(blocks.direct_from(1), blocks.rows(1).first);
      EXPECT_LT(blocks.direct_from(1) - blocks.rows(1).first,
                (blocks.rows(1).second - blocks.rows(1).first) / 2);
    }
  }
}

TEST(ForceBlocks, ARestoredListIsSplitAsTheBuiltOne) {
  // A checkpoint does not carry the touching counts; the plan recounts them from the reference
  // positions and must find what the build found (the work estimate the split starts from).
  const std::string state = flowing_state();
  Simulation built = restore(state, 1);
  const std::int64_t restored_builds = built.neighbours().builds();
  while (built.neighbours().builds() == restored_builds) built.run(10);
  ASSERT_EQ(built.neighbours().touching().size(), built.neighbours().rows());
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  write_checkpoint(file, built);
  Simulation restored = read_checkpoint(file, settings());
  ASSERT_TRUE(restored.neighbours().touching().empty());
  ForceBlocks a, b;
  a.plan(built.neighbours(), built.particles().radius(), built.box(), 2);
  b.plan(restored.neighbours(), restored.particles().radius(), restored.box(), 2);
  EXPECT_EQ(a.rows(0), b.rows(0));
  EXPECT_EQ(a.rows(1), b.rows(1));
  EXPECT_GT(a.rows(0).second, 0u);
}

}  // namespace
}  // namespace segrheo::dem
