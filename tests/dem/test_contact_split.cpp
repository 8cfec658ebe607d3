// ContactForces::add_rows split in two blocks of rows the way the two-thread step splits them
// (threaded_run.hpp): the first block sums its terms on the grains the second block integrates
// into partial sums of its own (PartialSums), the second lists its terms on the grains the first
// block reaches (ForceTarget::direct_from); the sums, then the listed terms, give every grain the
// bits of one loop over all rows, wherever the split falls, and the sums need no clearing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/contact_forces.hpp"

namespace segrheo::dem {
namespace {

bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// A settled tiny chute (grains in rows of increasing height, as sorted grains are), its list and
// its contacts' history.
const Simulation& settled_chute() {
  static const Simulation sim = [] {
    testing::ChuteScene scene = testing::tiny_chute(6.0, 6, 11);
    SimulationSettings settings;
    settings.incline = testing::degrees(25.0);
    Simulation s(std::move(scene.particles), scene.box, settings);
    s.run(30000);  // by t = 3 the layer has collapsed onto the base and shears
    return s;
  }();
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

}  // namespace
}  // namespace segrheo::dem
