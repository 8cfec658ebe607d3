// Sorting the grains in space (spatial_order.hpp, ParticleStore::permute, renumber): the sort is a
// permutation in (y, z, x) bin order, every array and every contact's shear history follow their
// grain, ids never change, and a run that sorts follows the same trajectories, by id, as one that
// does not, to round-off (the sums of forces change order).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/spatial_order.hpp"
#include "segrheo/dem/io/checkpoint.hpp"

namespace segrheo::dem {
namespace {

SimulationSettings chute_settings(int sort_every) {
  SimulationSettings s;
  s.incline = testing::degrees(25.0);
  s.sort_every = sort_every;
  return s;
}

TEST(ParticleStore, PermuteMovesEveryArrayAndKeepsIds) {
  ParticleStore p;
  for (int k = 0; k < 4; ++k) p.add_sphere({1.0 * k, 0.0, 0.0}, 1.0 + 0.1 * k, k, k == 2);
  p.set_mass(3, 7.0);
  p.velocity()[1] = {0.0, 2.0, 0.0};
  const Vec3* storage = p.position().data();
  const std::vector<std::size_t> order{3, 1, 0, 2};
  p.permute(order);
  EXPECT_EQ(p.position().data(), storage);  // same storage: pointers held by threads stay valid
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t id = order[k];
    EXPECT_EQ(p.id()[k], id);
    EXPECT_EQ(p.index_of(id), k);
    EXPECT_DOUBLE_EQ(p.position()[k].x, 1.0 * static_cast<double>(id));
    EXPECT_DOUBLE_EQ(p.radius()[k], 0.5 * (1.0 + 0.1 * static_cast<double>(id)));
    EXPECT_EQ(p.type()[k], static_cast<int>(id));
    EXPECT_EQ(p.frozen()[k] != 0, id == 2);
  }
  EXPECT_DOUBLE_EQ(p.mass()[p.index_of(3)], 7.0);
  EXPECT_DOUBLE_EQ(p.inverse_mass()[p.index_of(3)], 1.0 / 7.0);
  EXPECT_EQ(p.inverse_mass()[p.index_of(2)], 0.0);  // frozen: mobility 0 moved along
  EXPECT_DOUBLE_EQ(p.velocity()[p.index_of(1)].y, 2.0);
  EXPECT_THROW(p.permute(std::vector<std::size_t>{0, 1, 1, 2}), std::invalid_argument);
  EXPECT_THROW(p.permute(std::vector<std::size_t>{0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(p.set_ids(std::vector<std::size_t>{0, 4, 1, 2}), std::invalid_argument);
}

// A flowing chute (286 grains; by t = 3.5 the layer has collapsed onto the base and shears),
// saved so that runs with different settings start from the same bits.
std::string flowing_chute() {
  testing::ChuteScene scene = testing::tiny_chute(6.0, 10, 9);
  Simulation sim(std::move(scene.particles), scene.box, chute_settings(0));
  sim.run(35000);
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  write_checkpoint(file, sim);
  return file.str();
}

Simulation restore(const std::string& bytes, int sort_every) {
  std::stringstream file(bytes);
  return read_checkpoint(file, chute_settings(sort_every));
}

TEST(SpatialOrder, IsAPermutationInDepthThenZThenXBins) {
  const Simulation sim = restore(flowing_chute(), 0);  // the lattice order scrambled by the flow
  const ParticleStore& p = sim.particles();
  const double bin = 1.2;
  const auto order = spatial_order(p, bin);
  std::vector<std::size_t> sorted(order);
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> all(p.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  ASSERT_EQ(sorted, all);
  const auto key = [&](std::size_t i) {
    const Vec3 x = p.position()[i];
    return std::array<double, 3>{std::floor(x.y / bin), std::floor(x.z / bin),
                                 std::floor(x.x / bin)};
  };
  for (std::size_t k = 1; k < order.size(); ++k) {
    EXPECT_LE(key(order[k - 1]), key(order[k]));
    if (key(order[k - 1]) == key(order[k])) {
      EXPECT_LT(order[k - 1], order[k]);  // stable
    }
  }
  EXPECT_THROW((void)spatial_order(p, 0.0), std::invalid_argument);
}

TEST(SpatialOrder, RenumberKeepsEveryPairsShearHistory) {
  const Simulation sim = restore(flowing_chute(), 0);
  NeighbourList list = sim.neighbours();
  ContactHistory history = sim.history();
  ASSERT_GT(history.nonzero_entries(), 50u);
  const auto order = spatial_order(sim.particles(), 1.2);
  std::vector<int> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = static_cast<int>(k);
  renumber(list, history, order);
  EXPECT_EQ(list.pairs(), sim.neighbours().pairs());
  EXPECT_EQ(list.builds(), sim.neighbours().builds());
  EXPECT_EQ(history.nonzero_entries(), sim.history().nonzero_entries());
  const auto offsets = sim.neighbours().offsets();
  const auto partners = sim.neighbours().partners();
  for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      const int j = partners[static_cast<std::size_t>(k)];
      const int a = new_index[i], b = new_index[static_cast<std::size_t>(j)];
      ASSERT_GE(list.find(a, b), 0);
      // Grain i relative to grain j, whichever now comes first.
      EXPECT_EQ(history.shear_of(list, a, b), sim.history().shear()[static_cast<std::size_t>(k)]);
      EXPECT_EQ(list.reference_positions()[static_cast<std::size_t>(a)],
                sim.neighbours().reference_positions()[i]);
    }
  }
}

// The same run with a sort at every build and without any: by id, the same grains in the same
// places to round-off (the forces are summed in another order), and the same contacts.
TEST(SpatialOrder, ASortedRunFollowsTheUnsortedOneById) {
  const std::string state = flowing_chute();
  Simulation plain = restore(state, 0);
  Simulation sorted = restore(state, 1);
  const std::int64_t builds = plain.neighbours().builds();
  plain.run(2000);
  sorted.run(2000);
  const ParticleStore& p = plain.particles();
  const ParticleStore& q = sorted.particles();
  std::size_t moved = 0;
  double position = 0.0, velocity = 0.0;
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = q.index_of(id);
    moved += i != id ? 1 : 0;
    position =
        std::max(position, norm(plain.box().minimum_image(p.position()[id] - q.position()[i])));
    velocity = std::max(velocity, norm(p.velocity()[id] - q.velocity()[i]));
  }
  std::printf(
      "sorted at every build: %zu of %zu grains at another index; after 2000 steps "
      "position %.1e, velocity %.1e\n",
      moved, p.size(), position, velocity);
  EXPECT_GT(moved, p.size() / 2);  // the sort did reorder them
  EXPECT_GE(plain.neighbours().builds(), builds + 3);
  EXPECT_EQ(plain.neighbours().builds(), sorted.neighbours().builds());
  EXPECT_EQ(plain.last_overlap().contacts, sorted.last_overlap().contacts);
  EXPECT_LT(position, 1e-12);
  EXPECT_LT(velocity, 1e-9);
}

}  // namespace
}  // namespace segrheo::dem
