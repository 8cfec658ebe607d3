// DepthProfiles: the sphere-slab volume, phi of a simple cubic lattice (pi/6), the velocity of a
// rigid translation, and sigma_yy of a settled column against the weight of the grains above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "segrheo/dem/engine/units.hpp"
#include "segrheo/dem/measure/depth_profiles.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"

namespace segrheo::dem {
namespace {

TEST(DepthProfiles, SphereSlabVolumeIsExact) {
  const double r = 0.5, whole = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(DepthProfiles::sphere_slab_volume(0.0, r, -1.0, 1.0), whole, 1e-15);
  EXPECT_NEAR(DepthProfiles::sphere_slab_volume(0.0, r, 0.0, 1.0), 0.5 * whole, 1e-15);
  // A cap of height h = 0.2: pi h^2 (3 r - h) / 3.
  EXPECT_NEAR(DepthProfiles::sphere_slab_volume(0.0, r, 0.3, 2.0),
              std::numbers::pi * 0.04 * (1.5 - 0.2) / 3.0, 1e-15);
  EXPECT_EQ(DepthProfiles::sphere_slab_volume(0.0, r, 0.6, 2.0), 0.0);
  EXPECT_THROW(DepthProfiles(0.0, 0.0, 4, 1.0, 1.0), std::invalid_argument);
}

// Simple cubic lattice of touching spheres (spacing 1) in a 4 x 4 cell, 6 layers, centres at
// y = 0.5 .. 5.5, with every grain moving at (0.7, 0, 0): phi = pi/6 in every bin that the
// lattice fills, u_x = 0.7, gammadot = 0 and no kinetic stress (no fluctuations).
Simulation translated_lattice() {
  ParticleStore p;
  for (int ix = 0; ix < 4; ++ix) {
    for (int iy = 0; iy < 6; ++iy) {
      for (int iz = 0; iz < 4; ++iz) {
        const std::size_t i = p.add_sphere({ix + 0.5, iy + 0.5, iz + 0.5}, 1.0);
        p.velocity()[i] = {0.7, 0.0, 0.0};
      }
    }
  }
  SimulationSettings s;
  s.g = 0.0;
  return Simulation(std::move(p), Box::chute(4.0, 4.0), s);
}

TEST(DepthProfiles, SimpleCubicLatticeHasPiOverSixAndARigidTranslationHasUniformVelocity) {
  Simulation sim = translated_lattice();
  // Bins of 0.5 from y = -1 (two per layer: by symmetry each holds half of every sphere of its
  // layer, so pi/6 exactly) and of 1/3 (three per layer, different phi, averaging to pi/6).
  for (const double dy : {0.5, 1.0 / 3.0}) {
    const auto bins = static_cast<std::size_t>(std::lround(8.0 / dy));
    DepthProfiles profiles(-1.0, dy, bins, 4.0, 4.0);
    profiles.sample(sim);
    profiles.sample(sim);
    double worst = 0.0;
    for (std::size_t b = 0; b < bins; ++b) {
      const double y = profiles.bin_centre(b);
      if (y < 0.0 || y > 6.0) {
        EXPECT_EQ(profiles.packing_fraction(b), 0.0);
        continue;
      }
      EXPECT_NEAR(profiles.velocity(b), 0.7, 1e-12);
      EXPECT_NEAR(profiles.kinetic_stress_yy(b), 0.0, 1e-12);
      if (y > 0.5 && y < 5.5) {
        EXPECT_NEAR(profiles.shear_rate(b), 0.0, 1e-12);
      }
      worst = std::max(worst, std::fabs(profiles.packing_fraction(b) - std::numbers::pi / 6.0));
    }
    if (dy == 0.5) {
      std::printf("simple cubic, dy = 0.5: largest |phi - pi/6| = %.2e\n", worst);
      EXPECT_LT(worst, 1e-12);
    } else {
      double layer = 0.0;
      for (std::size_t b = 6; b < 9; ++b) layer += profiles.packing_fraction(b) / 3.0;
      std::printf(
          "simple cubic, dy = 1/3: phi in the thirds of layer [1, 2): %.4f %.4f %.4f, "
          "mean %.6f\n",
          profiles.packing_fraction(6), profiles.packing_fraction(7), profiles.packing_fraction(8),
          layer);
      EXPECT_NEAR(layer, std::numbers::pi / 6.0, 1e-12);
    }
  }
}

// A column settled on a bumpy base at theta = 0: in the static layer sigma_yy(y) is the weight per
// area of what lies above, W(y) = integral_y^top phi rho_p g cos(theta) dy'. Evaluated bin by bin
// from the measured phi: W_b = sum_{b' > b} phi_b' rho_p g dy + phi_b rho_p g dy / 2.
TEST(DepthProfiles, StressOfASettledColumnIsTheWeightAbove) {
  ChuteSceneSettings s;
  s.lx = 5.0;
  s.lz = 5.0;
  s.depth = 6.0;
  s.incline_degrees = 0.0;
  s.velocity_amplitude = 0.05;
  s.simulation.contact.restitution = 0.3;  // settles faster
  s.seed = 3;
  ChuteSceneResult scene = make_chute_scene(s);
  Simulation& sim = scene.simulation;
  sim.run(80000);  // t = 8: landed and at rest
  const double dy = 1.0;
  const std::size_t bins = 12;
  DepthProfiles profiles(scene.base_top, dy, bins, s.lx, s.lz);
  for (int k = 0; k < 20; ++k) {  // over t = 8 .. 18: the residual rattling averages out
    sim.run(500);
    profiles.sample(sim);
  }
  double weight_above = 0.0;
  std::vector<double> expected(bins);
  for (std::size_t b = bins; b-- > 0;) {
    const double w = profiles.packing_fraction(b) * kParticleDensity * dy;
    expected[b] = weight_above + 0.5 * w;
    weight_above += w;
  }
  double mean_speed = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    mean_speed += norm(sim.particles().velocity()[i]);
  mean_speed /= static_cast<double>(sim.particles().size());
  std::printf(
      "settled column 5 x 5 x 6 (mean speed %.1e): bin centre, phi, sigma_yy, weight "
      "above, sigma_xy\n",
      mean_speed);
  for (std::size_t b = 0; b < bins; ++b) {
    std::printf("  %5.2f  %.3f  %7.3f  %7.3f  %7.4f\n", profiles.bin_centre(b),
                profiles.packing_fraction(b), profiles.stress_yy(b), expected[b],
                profiles.stress_xy(b));
  }
  // The bins in the bulk of the layer, at least 1 d above the base and 2 d below the surface.
  for (std::size_t b = 1; b < bins && profiles.packing_fraction(b) > 0.5; ++b) {
    if (expected[b] < 1.5) break;
    EXPECT_NEAR(profiles.stress_yy(b), expected[b], 0.03 * expected[b]) << "bin " << b;
    EXPECT_LT(std::fabs(profiles.stress_xy(b)), 0.03 * expected[b]) << "bin " << b;
  }
  // The binned volume accounts for the grains: integral phi rho_p dy over the bins = the mass per
  // area of the mobile grains above the first bin's floor (the lowest grains sit partly in the
  // base's hollows, below it). Only the last snapshot is compared, so to round-off only when the
  // grains no longer move across that floor: 1e-3.
  double mobile_weight = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    if (sim.particles().frozen()[i] != 0) continue;
    mobile_weight += kParticleDensity * DepthProfiles::sphere_slab_volume(
                                            sim.particles().position()[i].y,
                                            sim.particles().radius()[i], scene.base_top, 1e9);
  }
  mobile_weight /= s.lx * s.lz;
  std::printf("weight per area above the base: binned %.4f, of the mobile grains %.4f\n",
              weight_above, mobile_weight);
  EXPECT_NEAR(weight_above, mobile_weight, 1e-3 * mobile_weight);
  EXPECT_GT(profiles.packing_fraction(2), 0.55);  // a dense packing at rest
  EXPECT_LT(profiles.packing_fraction(2), 0.70);
}

// Tilted to 15 degrees, below the angle of repose, the settled layer comes to rest, and the
// momentum balance of a steady uniform layer gives tau / P = tan(theta) at every depth (mu =
// tan theta, the stress ratio that mu(I) must reach for steady flow). While the layer still
// creeps or decelerates, tau / P is off by up to 8-15% near the top (inertia); how long that
// lasts depends on the realization (t = 8 to 10 here), hence the wait for a mean u_x < 5e-4.
TEST(DepthProfiles, StressRatioOfASteadyLayerOnAnInclineIsTanTheta) {
  ChuteSceneSettings s;
  s.lx = 5.0;
  s.lz = 5.0;
  s.depth = 6.0;
  s.incline_degrees = 15.0;
  s.velocity_amplitude = 0.05;
  s.simulation.contact.restitution = 0.3;
  s.seed = 4;
  ChuteSceneResult scene = make_chute_scene(s);
  Simulation& sim = scene.simulation;
  // Until the layer has stopped decelerating: the mean u_x below 5e-4 (t >= 8; the realization
  // decides how long it creeps, so a fixed time is not enough).
  const auto mean_u = [&sim] {
    const ParticleStore& p = sim.particles();
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) sum += p.frozen()[i] == 0 ? p.velocity()[i].x : 0.0;
    return sum / static_cast<double>(p.mobile_count());
  };
  sim.run(80000);
  for (int k = 0; k < 40 && std::fabs(mean_u()) > 5e-4; ++k) sim.run(10000);
  std::printf("settled at t = %.1f: mean u_x %.1e\n", sim.time(), mean_u());
  DepthProfiles profiles(scene.base_top, 1.0, 8, s.lx, s.lz);
  for (int k = 0; k < 20; ++k) {
    sim.run(100);
    profiles.sample(sim);
  }
  const double tan_theta = std::tan(15.0 * std::numbers::pi / 180.0);
  double u_max = 0.0;
  for (std::size_t b = 0; b < profiles.bins(); ++b) {
    u_max = std::max(u_max, std::fabs(profiles.velocity(b)));
  }
  std::printf("column creeping at 15 deg (tan = %.4f), max |u_x| %.1e: bin centre, phi, P, mu\n",
              tan_theta, u_max);
  for (std::size_t b = 0; b < profiles.bins(); ++b) {
    std::printf("  %5.2f  %.3f  %6.3f  %.4f\n", profiles.bin_centre(b),
                profiles.packing_fraction(b), profiles.pressure(b), profiles.friction(b));
  }
  EXPECT_LT(u_max, 0.05);  // barely moving
  for (std::size_t b = 0; b < profiles.bins() && profiles.pressure(b) > 1.5; ++b) {
    EXPECT_NEAR(profiles.friction(b), tan_theta, 0.01) << "bin " << b;
  }
}

// A layer flowing at 25 degrees (still accelerating in so small a box): u_x grows from the base
// to the surface, and in the bulk gammadot, mu, eta and I come out positive and of the sizes of a
// dense flow (I ~ 0.1-1, mu near tan(25 deg) = 0.47 less the acceleration's share).
TEST(DepthProfiles, FlowingLayerHasPositiveShearRateFrictionAndInertialNumber) {
  ChuteSceneSettings s;
  s.lx = 6.0;
  s.lz = 6.0;
  s.depth = 8.0;
  s.seed = 5;
  ChuteSceneResult scene = make_chute_scene(s);
  Simulation& sim = scene.simulation;
  sim.run(50000);
  DepthProfiles profiles(scene.base_top, 1.0, 10, s.lx, s.lz);
  for (int k = 0; k < 20; ++k) {
    sim.run(250);
    profiles.sample(sim);
  }
  std::printf("flowing layer at 25 deg: y, phi, u_x, gammadot, P, mu, eta, I\n");
  for (std::size_t b = 0; b < profiles.bins(); ++b) {
    std::printf("  %5.2f  %.3f  %6.3f  %6.3f  %6.3f  %6.3f  %7.3f  %6.3f\n", profiles.bin_centre(b),
                profiles.packing_fraction(b), profiles.velocity(b), profiles.shear_rate(b),
                profiles.pressure(b), profiles.friction(b), profiles.viscosity(b),
                profiles.inertial_number(b));
  }
  EXPECT_GT(profiles.velocity(6), profiles.velocity(1));
  for (std::size_t b = 1; b <= 4; ++b) {
    EXPECT_GT(profiles.shear_rate(b), 0.0) << "bin " << b;
    EXPECT_GT(profiles.friction(b), 0.2) << "bin " << b;
    EXPECT_LT(profiles.friction(b), 0.6) << "bin " << b;
    EXPECT_GT(profiles.viscosity(b), 0.0) << "bin " << b;
    EXPECT_GT(profiles.inertial_number(b), 0.01) << "bin " << b;
    EXPECT_LT(profiles.inertial_number(b), 2.0) << "bin " << b;
    EXPECT_GT(profiles.packing_fraction(b), 0.4) << "bin " << b;
  }
}

}  // namespace
}  // namespace segrheo::dem
