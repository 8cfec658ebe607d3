// Small scenes shared by the DEM tests: a pair of grains about to collide, a granular gas in a
// periodic box, and a tiny chute on a bumpy frozen base.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/particle_store.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem::testing {

inline Box open_box() { return Box({0.0, 0.0, 0.0}, {false, false, false}); }

// Two grains of diameters d0 (at lower x) and d1 whose surfaces are `gap` apart along x around
// `centre`, with relative velocity v_0 - v_1 = (v_n, v_t, 0): approaching at v_n, sliding past
// each other along y at v_t; the total momentum is zero.
inline ParticleStore colliding_pair(double d0, double d1, double v_n, double v_t, double gap = 1e-3,
                                    Vec3 centre = {0.0, 0.0, 0.0}) {
  ParticleStore p;
  const double half = 0.5 * (0.5 * (d0 + d1) + gap);
  p.add_sphere(centre - Vec3{half, 0.0, 0.0}, d0);
  p.add_sphere(centre + Vec3{half, 0.0, 0.0}, d1);
  const double m0 = p.mass()[0], m1 = p.mass()[1];
  // Relative velocity v_0 - v_1 = (v_n, v_t, 0); zero total momentum.
  const Vec3 relative{v_n, v_t, 0.0};
  p.velocity()[0] = (m1 / (m0 + m1)) * relative;
  p.velocity()[1] = -(m0 / (m0 + m1)) * relative;
  return p;
}

// n grains of diameter 1 at random non-overlapping positions in a fully periodic cube of side
// `side`, with random velocities of rms speed ~ `speed` per component and zero total momentum.
inline ParticleStore granular_gas(int n, double side, double speed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Box box = Box::fully_periodic(side, side, side);
  ParticleStore p;
  while (static_cast<int>(p.size()) < n) {
    const Vec3 x{side * u(rng), side * u(rng), side * u(rng)};
    bool free = true;
    for (const Vec3& y : p.position()) {
      if (norm2(box.minimum_image(x - y)) < 1.1 * 1.1) free = false;
    }
    if (free) p.add_sphere(x, 1.0);
  }
  Vec3 total{};
  for (Vec3& v : p.velocity()) {
    v = speed * Vec3{gauss(rng), gauss(rng), gauss(rng)};
    total += v;
  }
  for (Vec3& v : p.velocity()) v -= (1.0 / n) * total;
  return p;
}

struct ChuteScene {
  ParticleStore particles;
  Box box;
};

// A chute `side` x `side` (periodic x, z): a bumpy base of frozen grains on a square lattice of
// spacing 0.9 with heights jittered in [0, 0.3], and `layers` layers of mobile grains (d = 1) above
// it, each a square lattice of spacing ~1.14 with positions jittered by +-0.07, successive layers
// 1.1 apart and staggered by half a spacing (aligned columns would bounce in step for a long
// time), with random velocities of up to 0.25 per component.
inline ChuteScene tiny_chute(double side, int layers, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ChuteScene scene{ParticleStore{}, Box::chute(side, side)};
  const int base = static_cast<int>(std::floor(side / 0.9));
  const double base_spacing = side / base;
  for (int ix = 0; ix < base; ++ix) {
    for (int iz = 0; iz < base; ++iz) {
      scene.particles.add_sphere(
          {(ix + 0.5) * base_spacing, 0.3 * u(rng), (iz + 0.5) * base_spacing}, 1.0, 1, true);
    }
  }
  const int row = static_cast<int>(std::floor(side / 1.1));
  const double spacing = side / row;
  const auto jitter = [&] { return 0.14 * (u(rng) - 0.5); };
  for (int layer = 0; layer < layers; ++layer) {
    const double shift = layer % 2 == 0 ? 0.5 : 0.0;
    for (int ix = 0; ix < row; ++ix) {
      for (int iz = 0; iz < row; ++iz) {
        const Vec3 x{(ix + shift) * spacing + jitter(), 1.4 + 1.1 * layer + jitter(),
                     (iz + shift) * spacing + jitter()};
        const std::size_t i = scene.particles.add_sphere(Box::chute(side, side).wrap(x), 1.0);
        scene.particles.velocity()[i] = {0.5 * (u(rng) - 0.5), 0.5 * (u(rng) - 0.5),
                                         0.5 * (u(rng) - 0.5)};
      }
    }
  }
  return scene;
}

inline double degrees(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace segrheo::dem::testing
