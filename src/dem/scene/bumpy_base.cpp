#include "segrheo/dem/scene/bumpy_base.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {
namespace {

void validate(const BumpyBaseSettings& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.diameter) || !positive(s.thickness) || !positive(s.fill_height) ||
      !positive(s.fill_fraction) || s.fill_fraction > 0.35 || !positive(s.settle_speed) ||
      !positive(s.max_settle_time) || !std::isfinite(s.slice_height) || s.slice_height < 0.0) {
    throw std::invalid_argument("BumpyBase: sizes, fill fraction (0, 0.35] and times must be > 0");
  }
  // The neighbour search needs L >= 2 (largest pair cutoff) along the periodic axes.
  if (!std::isfinite(s.lx) || !std::isfinite(s.lz) || s.lx < 2.5 * s.diameter ||
      s.lz < 2.5 * s.diameter) {
    throw std::invalid_argument("BumpyBase: lx and lz must be at least 2.5 diameters");
  }
  // After settling, the column shrinks by about fill_fraction / 0.6.
  if (!std::isfinite(s.slice_scan) || s.slice_scan < 0.0 || !positive(s.slice_step) ||
      s.slice_height + s.slice_scan + s.thickness > 0.8 * s.fill_height * s.fill_fraction / 0.6) {
    throw std::invalid_argument("BumpyBase: the slice does not fit in the settled column");
  }
}

}  // namespace

ParticleStore make_bumpy_base(const BumpyBaseSettings& s) {
  validate(s);
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double d = s.diameter;
  const Box box = Box::chute(s.lx, s.lz);

  // 1. Temporary floor: a square lattice of spacing ~0.8 d with every grain moved by up to
  // +-0.2 d in x and z and up to 0.5 d in y (frozen; their mutual overlaps do not matter). A flat,
  // regular floor would template a crystal (frictionless spheres on a square lattice stack as
  // fcc, phi = 0.74); a rough one lets the packing be random. The gaps stay below 1.2 d, too narrow
  // for a grain to fall through.
  ParticleStore store;
  const int nx = std::max(1, static_cast<int>(std::floor(s.lx / (0.8 * d))));
  const int nz = std::max(1, static_cast<int>(std::floor(s.lz / (0.8 * d))));
  for (int ix = 0; ix < nx; ++ix) {
    for (int iz = 0; iz < nz; ++iz) {
      const Vec3 x{(ix + 0.5) * s.lx / nx + 0.4 * d * (u(rng) - 0.5), 0.5 * d * u(rng),
                   (iz + 0.5) * s.lz / nz + 0.4 * d * (u(rng) - 0.5)};
      store.add_sphere(box.wrap(x), d, s.type, true);
    }
  }
  const std::size_t floor_count = store.size();

  // Random sequential addition in y in [d, d + fill_height): the target count from fill_fraction,
  // gaps of 2% of d so that no pair starts in contact. The cell grid keeps the overlap test local.
  const double y_bottom = 1.55 * d;  // clear of the floor (centres up to 0.5 d)
  const double volume = s.lx * s.lz * s.fill_height;
  const auto target =
      static_cast<std::size_t>(s.fill_fraction * volume / (std::numbers::pi / 6.0 * d * d * d));
  const double min_gap2 = (1.02 * d) * (1.02 * d);
  const int cx = std::max(1, static_cast<int>(std::floor(s.lx / (1.02 * d))));
  const int cy = std::max(1, static_cast<int>(std::floor(s.fill_height / (1.02 * d))));
  const int cz = std::max(1, static_cast<int>(std::floor(s.lz / (1.02 * d))));
  std::vector<std::vector<Vec3>> cells(static_cast<std::size_t>(cx * cy * cz));
  const auto cell_of = [&](int ix, int iy, int iz) -> std::vector<Vec3>& {
    ix = (ix % cx + cx) % cx;
    iz = (iz % cz + cz) % cz;
    return cells[static_cast<std::size_t>((ix * cy + iy) * cz + iz)];
  };
  std::size_t placed = 0;
  const std::size_t max_attempts = 200 * target + 1000;
  for (std::size_t attempt = 0; attempt < max_attempts && placed < target; ++attempt) {
    const Vec3 x{s.lx * u(rng), y_bottom + s.fill_height * u(rng), s.lz * u(rng)};
    const int ix = std::min(cx - 1, static_cast<int>(x.x / s.lx * cx));
    const int iy = std::min(cy - 1, static_cast<int>((x.y - y_bottom) / s.fill_height * cy));
    const int iz = std::min(cz - 1, static_cast<int>(x.z / s.lz * cz));
    bool free = true;
    for (int ax = -1; ax <= 1 && free; ++ax) {
      for (int ay = -1; ay <= 1 && free; ++ay) {
        if (iy + ay < 0 || iy + ay >= cy) continue;
        for (int az = -1; az <= 1 && free; ++az) {
          for (const Vec3& other : cell_of(ix + ax, iy + ay, iz + az)) {
            if (norm2(box.minimum_image(x - other)) < min_gap2) {
              free = false;
              break;
            }
          }
        }
      }
    }
    if (!free) continue;
    cell_of(ix, iy, iz).push_back(x);
    store.add_sphere(x, d, s.type);
    ++placed;
  }

  // 2. Settle: frictionless, strongly damped, straight down.
  SimulationSettings settings;
  settings.incline = 0.0;
  settings.contact.friction = 0.0;
  settings.contact.restitution = 0.3;
  Simulation sim(std::move(store), box, settings);
  const auto steps_per_check = static_cast<std::int64_t>(std::ceil(0.5 / settings.dt));
  const auto max_checks = static_cast<std::int64_t>(std::ceil(s.max_settle_time / 0.5));
  for (std::int64_t check = 0; check < max_checks; ++check) {
    sim.run(steps_per_check);
    double v2 = 0.0;
    for (const Vec3& v : sim.particles().velocity()) v2 = std::max(v2, norm2(v));
    if (check >= 2 && v2 < s.settle_speed * s.settle_speed) break;
  }

  // 3. The slice with the smallest widest gap, moved to [0, thickness) and frozen.
  const ParticleStore& settled = sim.particles();
  const auto slice = [&](double y0) {
    ParticleStore base;
    for (std::size_t i = floor_count; i < settled.size(); ++i) {
      const Vec3 x = box.wrap(settled.position()[i]);
      if (x.y >= y0 && x.y < y0 + s.thickness) {
        base.add_sphere({x.x, x.y - y0, x.z}, d, s.type, true);
      }
    }
    return base;
  };
  const int candidates = 1 + static_cast<int>(std::floor(s.slice_scan / s.slice_step + 1e-9));
  ParticleStore best = slice(s.slice_height);
  double best_gap = widest_gap(best, s.lx, s.lz);
  for (int k = 1; k < candidates; ++k) {
    ParticleStore candidate = slice(s.slice_height + s.slice_step * k);
    const double gap = widest_gap(candidate, s.lx, s.lz);
    if (gap < best_gap) {
      best_gap = gap;
      best = std::move(candidate);
    }
  }
  return best;
}

double widest_gap(const ParticleStore& base, double lx, double lz, double grid) {
  if (!(grid > 0.0)) throw std::invalid_argument("widest_gap: grid must be > 0");
  const Box box = Box::chute(lx, lz);
  const auto gx = static_cast<int>(std::ceil(lx / grid));
  const auto gz = static_cast<int>(std::ceil(lz / grid));
  double worst2 = 0.0;
  for (int ix = 0; ix < gx; ++ix) {
    for (int iz = 0; iz < gz; ++iz) {
      const Vec3 point{ix * grid, 0.0, iz * grid};
      double nearest2 = std::numeric_limits<double>::infinity();
      for (const Vec3& x : base.position()) {
        Vec3 separation = box.minimum_image(point - x);
        separation.y = 0.0;
        nearest2 = std::min(nearest2, norm2(separation));
        if (nearest2 <= worst2) break;  // this point cannot raise the maximum
      }
      worst2 = std::max(worst2, nearest2);
    }
  }
  return std::sqrt(worst2);
}

void append_particles(ParticleStore& particles, const ParticleStore& base, double y_offset) {
  for (std::size_t i = 0; i < base.size(); ++i) {
    const Vec3 x = base.position()[i];
    particles.add_sphere({x.x, x.y + y_offset, x.z}, 2.0 * base.radius()[i], base.type()[i],
                         base.frozen()[i] != 0);
  }
}

}  // namespace segrheo::dem
