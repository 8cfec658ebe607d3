// ContactForces::add_rows split in two blocks of rows the way the two-thread step splits them
// (threaded_run.hpp): the first block sums its terms on the grains the second block integrates
// into partial sums of its own (PartialSums), the second lists its terms on the grains the first
// block reaches (ForceTarget::direct_from); the sums, then the listed terms, give every grain the
// bits of one loop over all rows, wherever the split falls, and the sums need no clearing. Rows
// done a step ahead (the first thread's lowest, the second's highest, their terms on grains that
// lower rows reach kept in a list) give the same bits too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "dem_scenes.hpp"
#include "segrheo/dem/contact_forces.hpp"
#include "segrheo/dem/force_blocks.hpp"

namespace segrheo::dem {
namespace {

bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// A tiny chute after 3 time units (the layer has collapsed onto the base and shears; grains in
// rows of increasing height, as sorted grains are), its list and its contacts' history.
Simulation settled(double side, int layers, std::uint64_t seed) {
  testing::ChuteScene scene = testing::tiny_chute(side, layers, seed);
  SimulationSettings settings;
  settings.incline = testing::degrees(25.0);
  Simulation s(std::move(scene.particles), scene.box, settings);
  s.run(30000);
  return s;
}

const Simulation& settled_chute() {
  static const Simulation sim = settled(6.0, 6, 11);
  return sim;
}

// A wider one, deep enough that a block of rows reaches only a few layers of the next.
const Simulation& wider_chute() {
  static const Simulation sim = settled(8.0, 10, 21);
  return sim;
}

TEST(ContactSplit, PartialSumsAndListedTermsGiveTheBitsOfOneLoop) {
  const Simulation& sim = settled_chute();
  const NeighbourList& list = sim.neighbours();
  const ContactForces forces(sim.contact_law());
  const double dt = sim.settings().dt;
  const std::size_t n = sim.particles().size();

  ParticleStore serial = sim.particles();
  ContactHistory serial_history = sim.history();
  serial.clear_forces();
  forces.add(serial, sim.box(), list, serial_history, dt, true);

  for (const std::size_t r1 : {n / 3, n / 2, 2 * n / 3}) {
    SCOPED_TRACE(r1);
    // d1: one past the farthest grain the first block's rows reach.
    std::size_t d1 = r1;
    for (std::size_t i = 0; i < r1; ++i) {
      for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
        d1 = std::max(d1,
                      static_cast<std::size_t>(list.partners()[static_cast<std::size_t>(k)]) + 1);
      }
    }
    ASSERT_GT(d1, r1) << "the split must cut some pairs";

    ParticleStore split = sim.particles();
    ContactHistory split_history = sim.history();
    split.clear_forces();
    // Stale sums from an earlier step: only the marked ones may be read.
    const double stale = std::numeric_limits<double>::quiet_NaN();
    std::vector<Vec3> sum_force(d1 - r1, Vec3{stale, stale, stale});
    std::vector<Vec3> sum_torque(d1 - r1, Vec3{stale, stale, stale});
    std::vector<unsigned char> seen(d1 - r1, 0);
    const PartialSums sums{r1, sum_force.data(), sum_torque.data(), seen.data()};
    forces.add_rows(split, sim.box(), list, split_history, dt, true, 0, r1,
                    ForceTarget{split.force().data(), split.torque().data(), 0, nullptr, &sums});
    for (std::size_t j = r1; j < n; ++j) {
      EXPECT_TRUE(same(split.force()[j], Vec3{})) << "the first block wrote grain " << j;
    }
    std::vector<BorderTerm> terms;
    forces.add_rows(split, sim.box(), list, split_history, dt, true, r1, n,
                    ForceTarget{split.force().data(), split.torque().data(), d1, &terms});

    const auto marked = std::count_if(seen.begin(), seen.end(), [](auto m) { return m != 0; });
    store_partial_sums(sums, d1 - r1, split.force().data(), split.torque().data());
    add_border_terms(terms, split.force().data(), split.torque().data());
    EXPECT_GT(marked, 0);
    EXPECT_FALSE(terms.empty());

    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_TRUE(same(split.force()[i], serial.force()[i])) << "force of grain " << i;
      EXPECT_TRUE(same(split.torque()[i], serial.torque()[i])) << "torque of grain " << i;
    }
    for (std::size_t k = 0; k < list.pairs(); ++k) {
      EXPECT_TRUE(same(split_history.shear()[k], serial_history.shear()[k])) << "entry " << k;
    }
  }
}

TEST(ContactSplit, RowsDoneAheadGiveTheBitsOfOneLoop) {
  // The two-thread step's order (threaded_run.cpp): the first thread's rows [0, L) early, then its
  // rows [L, r1); the second's rows [U, V) early, terms on grains below reach(U) kept; then its
  // rows [r1, U), the kept terms, its rows [V, n); the first's sums and the second's listed terms
  // on the border grains last.
  const Simulation& sim = wider_chute();
  const NeighbourList& list = sim.neighbours();
  const ContactForces forces(sim.contact_law());
  const double dt = sim.settings().dt;
  const std::size_t n = sim.particles().size();
  ForceBlocks blocks;
  blocks.plan(list, sim.particles().radius(), sim.box(), 2);

  ParticleStore serial = sim.particles();
  ContactHistory serial_history = sim.history();
  serial.clear_forces();
  forces.add(serial, sim.box(), list, serial_history, dt, true);

  // n / 3: the second thread's kept terms share grains with its later rows (for this scene);
  // n / 2: the first thread does a fifth of the rows ahead.
  std::size_t most_ahead = 0;
  for (const std::size_t r1 : {n / 3, n / 2}) {
    SCOPED_TRACE(r1);
    const std::size_t d1 = blocks.reach(r1);
    const std::size_t ahead_first = blocks.rows_below(r1 - 5);  // L
    most_ahead = std::max(most_ahead, ahead_first);
    const std::size_t u = blocks.reach(r1 + 5);
    ASSERT_GT(blocks.reach(u), u + 1) << "rows below U must reach past it";
    for (const std::size_t v : {u + 1, u + 4, (u + blocks.reach(u)) / 2, n}) {
      SCOPED_TRACE(v);
      ParticleStore split = sim.particles();
      ContactHistory history = sim.history();
      split.clear_forces();
      Vec3* force = split.force().data();
      Vec3* torque = split.torque().data();
      forces.add_rows(split, sim.box(), list, history, dt, true, 0, ahead_first,
                      ForceTarget{force, torque, 0, nullptr});
      std::vector<BorderTerm> kept;
      forces.add_rows(split, sim.box(), list, history, dt, true, u, v,
                      ForceTarget{force, torque, blocks.reach(u), &kept});
      EXPECT_FALSE(kept.empty());

      std::vector<Vec3> sum_force(d1 - r1), sum_torque(d1 - r1);
      std::vector<unsigned char> seen(d1 - r1, 0);
      const PartialSums sums{r1, sum_force.data(), sum_torque.data(), seen.data()};
      forces.add_rows(split, sim.box(), list, history, dt, true, ahead_first, r1,
                      ForceTarget{force, torque, 0, nullptr, &sums});
      std::vector<BorderTerm> terms;
      const ForceTarget second{force, torque, d1, &terms};
      forces.add_rows(split, sim.box(), list, history, dt, true, r1, u, second);
      add_border_terms(kept, force, torque);
      forces.add_rows(split, sim.box(), list, history, dt, true, v, n, second);
      store_partial_sums(sums, d1 - r1, force, torque);
      add_border_terms(terms, force, torque);

      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_TRUE(same(split.force()[i], serial.force()[i])) << "force of grain " << i;
        EXPECT_TRUE(same(split.torque()[i], serial.torque()[i])) << "torque of grain " << i;
      }
      for (std::size_t k = 0; k < list.pairs(); ++k) {
        EXPECT_TRUE(same(history.shear()[k], serial_history.shear()[k])) << "entry " << k;
      }
    }
  }
  EXPECT_GT(most_ahead, n / 5);
}

}  // namespace
}  // namespace segrheo::dem
