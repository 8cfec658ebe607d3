// The composition the closures see: its binary view (S and L, r, R), masses and the mixture means
// over the local fractions of every species, against their definitions; the binary composition's
// volume mean is the binary formula to the bit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "segrheo/closures/composition.hpp"
#include "segrheo/closures/parameters.hpp"
#include "segrheo/closures/shear_scaled_diffusivity.hpp"

namespace {

using segrheo::Composition;
using segrheo::Constituent;

TEST(Composition, BinaryKeepsSThenLAndGivesTheBinaryMeansToTheBit) {
  const Composition c = Composition::binary(1.5, 0.3, 2.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.small(), 0u);
  EXPECT_EQ(c.large(), 1u);
  EXPECT_DOUBLE_EQ(c.size_ratio(), 1.5);
  EXPECT_DOUBLE_EQ(c.density_ratio(), 2.0);
  EXPECT_DOUBLE_EQ(c.mass(1), 2.0 * 1.5 * 1.5 * 1.5);
  EXPECT_DOUBLE_EQ(c[0].fraction, 0.7);
  for (double f : {0.0, 0.1, 0.3, 0.77, 1.0}) {
    const segrheo::BinaryFractions x(f);
    std::array<double, 2> g{};
    EXPECT_EQ(c.volume_mean_diameter(x.view(), g), 1.0 + (1.5 - 1.0) * f);
    EXPECT_EQ(g[1] - g[0], 0.5);
    EXPECT_EQ(c.sauter_mean_diameter(x.view()), 1.0 / (f / 1.5 + (1.0 - f)));
    EXPECT_DOUBLE_EQ(c.particle_density(x.view()), 1.0 + f);
  }
  // Equal sizes, a density difference alone: species 1 is still L.
  const Composition heavy = Composition::binary(1.0, 0.5, 3.0);
  EXPECT_EQ(heavy.large(), 1u);
  EXPECT_DOUBLE_EQ(heavy.density_ratio(), 3.0);
}

TEST(Composition, ThreeSpeciesMeansAndTheirGradientsOnTheSimplex) {
  // Listed out of order: S is the 1.0, L the 2.0 (the last listed of the largest).
  const Composition c({{1.5, 1.0, 0.3}, {1.0, 1.0, 0.4}, {2.0, 2.5, 0.2}, {2.0, 1.0, 0.1}});
  EXPECT_EQ(c.small(), 1u);
  EXPECT_EQ(c.large(), 3u);
  EXPECT_DOUBLE_EQ(c.size_ratio(), 2.0);
  EXPECT_DOUBLE_EQ(c.mass(2), 2.5 * 8.0);
  const std::vector<double> f{0.25, 0.35, 0.3, 0.1};
  double volume = 0.0, inverse = 0.0, rho = 0.0;
  for (std::size_t n = 0; n < c.size(); ++n) {
    volume += f[n] * c[n].diameter;
    inverse += f[n] / c[n].diameter;
    rho += f[n] * c[n].density;
  }
  std::vector<double> gv(4), gs(4);
  EXPECT_NEAR(c.volume_mean_diameter(f, gv), volume, 1e-15);
  EXPECT_NEAR(c.sauter_mean_diameter(f, gs), 1.0 / inverse, 1e-15);
  EXPECT_NEAR(c.particle_density(f), rho, 1e-15);
  // Along every direction that keeps the sum, e_i - e_j, the gradient gives the derivative.
  const double h = 1e-6;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      if (i == j) continue;
      std::vector<double> up = f, down = f;
      up[i] += h, up[j] -= h, down[i] -= h, down[j] += h;
      const double dv = (c.volume_mean_diameter(up) - c.volume_mean_diameter(down)) / (2 * h);
      const double ds = (c.sauter_mean_diameter(up) - c.sauter_mean_diameter(down)) / (2 * h);
      EXPECT_NEAR(gv[i] - gv[j], dv, 1e-8) << i << j;
      EXPECT_NEAR(gs[i] - gs[j], ds, 1e-8) << i << j;
    }
}

TEST(Composition, RefusesAnotherNumberOfFractionsThanItsSpecies) {
  const Composition c({{1.0, 1.0, 0.4}, {1.5, 1.0, 0.3}, {2.0, 1.0, 0.3}});
  const segrheo::BinaryFractions two(0.5);
  std::vector<double> three{0.3, 0.3, 0.4}, gradient(2);
  EXPECT_THROW((void)c.volume_mean_diameter(two.view()), std::invalid_argument);
  EXPECT_THROW((void)c.sauter_mean_diameter(two.view()), std::invalid_argument);
  EXPECT_THROW((void)c.particle_density(two.view()), std::invalid_argument);
  EXPECT_THROW((void)c.volume_mean_diameter(three, gradient), std::invalid_argument);
  EXPECT_NO_THROW((void)c.volume_mean_diameter(three));
  // The binary form of a closure built for three species is refused, not read past its end.
  segrheo::ParameterSet p;
  p.reals["b"] = 0.04;
  const segrheo::ShearScaledDiffusivity d(p, segrheo::CaseContext{.composition = c});
  EXPECT_THROW((void)d.sensitivity(0.5, 1.0), std::invalid_argument);
  EXPECT_NEAR(d.diffusivity(three, 1.0), 0.04 * 1.55 * 1.55, 1e-15);
}

}  // namespace
