// The cell list against brute force on random bidisperse configurations, and the contact history
// across rebuilds.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "dem_scenes.hpp"
#include "segrheo/dem/engine/cell_list.hpp"
#include "segrheo/dem/engine/neighbour_list.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {
namespace {

using PairSet = std::set<std::pair<int, int>>;

// n grains uniformly at random (overlaps allowed: the list must not care) in
// [0, lx) x [y_lo, y_hi) x [0, lz), one in seven of diameter d_large and the others of d = 1;
// every tenth grain frozen.
ParticleStore random_bidisperse(int n, double d_large, double lx, double lz, double y_lo,
                                double y_hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleStore p;
  for (int i = 0; i < n; ++i) {
    const double d = i % 7 == 3 ? d_large : 1.0;
    p.add_sphere({lx * u(rng), y_lo + (y_hi - y_lo) * u(rng), lz * u(rng)}, d, 0, i % 10 == 0);
  }
  return p;
}

PairSet brute_force(const ParticleStore& p, const Box& box, double skin) {
  PairSet pairs;
  const auto x = p.position();
  const auto r = p.radius();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.frozen()[i] != 0 && p.frozen()[j] != 0) continue;
      const double reach = r[i] + r[j] + skin;
      if (norm2(box.minimum_image(x[i] - x[j])) < reach * reach) {
        pairs.insert({static_cast<int>(i), static_cast<int>(j)});
      }
    }
  }
  return pairs;
}

PairSet listed(const NeighbourList& list) {
  PairSet pairs;
  for (std::size_t i = 0; i < list.rows(); ++i) {
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const int j = list.partners()[static_cast<std::size_t>(k)];
      EXPECT_GT(j, static_cast<int>(i));
      if (k > list.offsets()[i]) {
        EXPECT_LT(list.partners()[static_cast<std::size_t>(k) - 1], j);  // sorted, no duplicate
      }
      pairs.insert({static_cast<int>(i), j});
    }
  }
  EXPECT_EQ(pairs.size(), list.pairs());
  return pairs;
}

void expect_same_pairs(const ParticleStore& p, const Box& box, double skin, int classes) {
  CellList cells;
  NeighbourList list(skin);
  list.build(p, box, cells);
  EXPECT_EQ(cells.size_classes(), classes);
  const PairSet expected = brute_force(p, box, skin);
  EXPECT_GT(expected.size(), 100u);
  EXPECT_EQ(listed(list), expected);
}

TEST(NeighbourList, MatchesBruteForceOnABidisperseChuteConfiguration) {
  // The chute's geometry: periodic x, z; open y. Large grains d = 2 (size ratio 2), one in seven.
  const ParticleStore p = random_bidisperse(800, 2.0, 9.3, 8.1, -1.0, 12.0, 1);
  expect_same_pairs(p, Box::chute(9.3, 8.1), 0.2, 2);
  // Size ratio 1.5, a larger skin.
  const ParticleStore q = random_bidisperse(800, 1.5, 9.3, 8.1, 0.0, 9.0, 2);
  expect_same_pairs(q, Box::chute(9.3, 8.1), 0.35, 2);
}

TEST(NeighbourList, MatchesBruteForceInBoxesNarrowerThanTheStencil) {
  // 5 x 4.9 is two cells of the large grains' grid each way, and four of the small grains' grid,
  // which a large grain searches two cells each way: the stencils wrap around onto themselves,
  // and no cell may be visited twice. 2.5 is two cells of a monodisperse grid.
  const ParticleStore p = random_bidisperse(300, 2.0, 5.0, 4.9, 0.0, 20.0, 3);
  expect_same_pairs(p, Box::chute(5.0, 4.9), 0.2, 2);
  const ParticleStore q = random_bidisperse(400, 1.0, 2.5, 2.5, 0.0, 60.0, 4);
  expect_same_pairs(q, Box::chute(2.5, 2.5), 0.2, 1);
  const ParticleStore f = random_bidisperse(500, 2.0, 5.0, 5.0, 0.0, 5.0, 5);
  expect_same_pairs(f, Box::fully_periodic(5.0, 5.0, 5.0), 0.2, 2);
}

TEST(NeighbourList, RejectsABoxTooSmallForOneImage) {
  const ParticleStore p = random_bidisperse(50, 2.0, 4.0, 4.0, 0.0, 3.0, 6);
  CellList cells;
  NeighbourList list(0.2);
  EXPECT_THROW(list.build(p, Box::chute(4.0, 4.0), cells), std::invalid_argument);
}

TEST(NeighbourList, AsksForARebuildOnceAGrainMovedHalfTheSkin) {
  ParticleStore p = random_bidisperse(100, 2.0, 9.0, 9.0, 0.0, 5.0, 7);
  CellList cells;
  NeighbourList list(0.2);
  list.build(p, Box::chute(9.0, 9.0), cells);
  EXPECT_FALSE(list.needs_rebuild(p.position()));
  p.position()[17].y += 0.0999;
  EXPECT_FALSE(list.needs_rebuild(p.position()));
  p.position()[17].y += 0.0002;
  EXPECT_TRUE(list.needs_rebuild(p.position()));
  p.position()[17].y = std::nan("");
  EXPECT_TRUE(list.needs_rebuild(p.position()));
}

// A sliding, rolling contact integrated twice: with a skin so large that the list is never
// rebuilt, and with one so small that it is rebuilt almost every step. The shear history must be
// carried over at each rebuild, so both runs agree bit for bit.
TEST(ContactHistory, IsCarriedAcrossRebuildsUnchanged) {
  const auto run = [](double skin) {
    ParticleStore p = testing::colliding_pair(1.0, 2.0, 1.0, 0.4, 1e-3, {4.0, 4.0, 4.0});
    p.add_sphere({1.0, 1.0, 1.0}, 1.0);  // a bystander
    SimulationSettings s;
    s.g = 0.0;
    s.skin = skin;
    Simulation sim(std::move(p), Box::chute(12.0, 12.0), s);
    std::vector<Vec3> shear;
    for (int i = 0; i < 120; ++i) {
      sim.step();
      // Of grain 0 relative to grain 1, by id: the sorts may have moved them.
      const ParticleStore& q = sim.particles();
      shear.push_back(sim.history().shear_of(sim.neighbours(), static_cast<int>(q.index_of(0)),
                                             static_cast<int>(q.index_of(1))));
    }
    return std::make_pair(shear, sim.neighbours().builds());
  };
  const auto [once, builds_once] = run(1.0);
  const auto [often, builds_often] = run(1e-4);
  EXPECT_EQ(builds_once, 1);
  EXPECT_GT(builds_often, 40);
  ASSERT_EQ(once.size(), often.size());
  int loaded = 0;
  for (std::size_t i = 0; i < once.size(); ++i) {
    EXPECT_EQ(once[i], often[i]) << "step " << i + 1;
    if (norm(once[i]) > 0.0) ++loaded;
  }
  EXPECT_GT(loaded, 30);  // the contact lasted and carried a shear
}

}  // namespace
}  // namespace segrheo::dem
