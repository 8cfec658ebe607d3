// BumpyBase: a 1.2 d_S slice of a random packing, frozen, covering the periodic cell (no hole
// wider than ~1 d_S looking down y), the same for the same seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/scene/bumpy_base.hpp"

namespace segrheo::dem {
namespace {

BumpyBaseSettings small_base(std::uint64_t seed) {
  BumpyBaseSettings s;
  s.lx = 6.0;
  s.lz = 6.0;
  s.seed = seed;
  return s;
}

// The largest horizontal distance from a grid point (spacing 0.1 d) to the nearest base centre.
double brute_force_gap(const ParticleStore& base, double lx, double lz) {
  const Box box = Box::chute(lx, lz);
  double worst = 0.0;
  for (double gx = 0.0; gx < lx; gx += 0.1) {
    for (double gz = 0.0; gz < lz; gz += 0.1) {
      double nearest2 = 1e300;
      for (const Vec3& x : base.position()) {
        Vec3 d = box.minimum_image(Vec3{gx, 0.0, gz} - x);
        d.y = 0.0;
        nearest2 = std::min(nearest2, norm2(d));
      }
      worst = std::max(worst, std::sqrt(nearest2));
    }
  }
  return worst;
}

class BumpyBaseSeed : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(BumpyBaseSeed, CoversTheCellIsFrozenAndFitsTheSlab) {
  const ParticleStore base = make_bumpy_base(small_base(GetParam()));
  ASSERT_GT(base.size(), 0U);
  double y_lo = 1e300, y_hi = -1e300;
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_EQ(base.frozen()[i], 1);
    EXPECT_EQ(base.type()[i], 1);
    EXPECT_EQ(base.inverse_mass()[i], 0.0);
    const Vec3 x = base.position()[i];
    y_lo = std::min(y_lo, x.y);
    y_hi = std::max(y_hi, x.y);
    EXPECT_GE(x.x, 0.0);
    EXPECT_LT(x.x, 6.0);
    EXPECT_GE(x.z, 0.0);
    EXPECT_LT(x.z, 6.0);
  }
  const double gap = brute_force_gap(base, 6.0, 6.0);
  EXPECT_NEAR(widest_gap(base, 6.0, 6.0), gap, 1e-12);
  // No two grains overlap by more than the settling's elastic compression.
  const Box box = Box::chute(6.0, 6.0);
  double min_distance = 1e300;
  for (std::size_t i = 0; i < base.size(); ++i) {
    for (std::size_t j = i + 1; j < base.size(); ++j) {
      min_distance =
          std::min(min_distance, norm(box.minimum_image(base.position()[i] - base.position()[j])));
    }
  }
  const double areal_density = static_cast<double>(base.size()) / 36.0;
  std::printf(
      "bumpy base 6 x 6, seed %llu: %zu grains (%.2f per d^2), centres in y [%.3f, %.3f], widest "
      "gap "
      "%.3f d, closest pair %.4f d\n",
      static_cast<unsigned long long>(GetParam()), base.size(), areal_density, y_lo, y_hi, gap,
      min_distance);
  EXPECT_GE(y_lo, 0.0);
  EXPECT_LT(y_hi, 1.2);
  EXPECT_GT(y_hi - y_lo, 1.0);  // it is a slab, not a layer
  EXPECT_LT(gap, 0.75);
  EXPECT_GT(min_distance, 0.99);
  // A dense random packing (phi ~ 0.6) holds 0.6 * 1.2 / (pi/6) = 1.38 centres per d^2 of slab.
  EXPECT_GT(areal_density, 1.1);
  EXPECT_LT(areal_density, 1.6);
}

INSTANTIATE_TEST_SUITE_P(Seeds, BumpyBaseSeed, ::testing::Values(7U, 8U, 9U));

TEST(BumpyBase, IsReproducibleForASeedAndDiffersBetweenSeeds) {
  const ParticleStore a = make_bumpy_base(small_base(11));
  const ParticleStore b = make_bumpy_base(small_base(11));
  const ParticleStore c = make_bumpy_base(small_base(12));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.position()[i], b.position()[i]);
  bool differs = a.size() != c.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) {
    differs = !(a.position()[i] == c.position()[i]);
  }
  EXPECT_TRUE(differs);
}

TEST(BumpyBase, RejectsABoxTooSmallOrASliceThatDoesNotFit) {
  BumpyBaseSettings s = small_base(1);
  s.lx = 2.0;
  EXPECT_THROW(make_bumpy_base(s), std::invalid_argument);
  s = small_base(1);
  s.slice_height = 6.0;
  EXPECT_THROW(make_bumpy_base(s), std::invalid_argument);
}

}  // namespace
}  // namespace segrheo::dem
