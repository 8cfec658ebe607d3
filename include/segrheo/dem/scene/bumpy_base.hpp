// BumpyBase: the rough floor of the chute (docs/theory.md, "DEM scene and protocol"): a slice
// 1.2 d_S thick of a random packing of small grains that fills the periodic x-z cell, frozen.
//
// The packing is made with the engine itself, so that it is a packing of the same spheres:
//   1. grains of diameter d are placed at random, without overlap (random sequential addition), in
//      a column of height `fill_height` above a temporary frozen square floor of spacing d;
//   2. they settle under g = (0, -1, 0) with strong damping (e_n = 0.3) and no friction (so the
//      packing becomes dense, phi ~ 0.6 as a random close packing, rather than a loose frictional
//      one), until the fastest grain is slower than `settle_speed` or `max_settle_time` is reached;
//   3. the grains whose centres lie in [y_0, y_0 + thickness) are kept, moved down by y_0 so the
//      slice occupies [0, thickness), and frozen. y_0 is the candidate in slice_height +
//      {0, slice_step, ..., slice_scan} (slice_height above the temporary floor, far enough for its
//      structure to have faded) whose slice has the smallest widest_gap(): a slice of a random
//      packing is random, and some leave holes wider than others.
// Everything is seeded (std::mt19937_64) and runs on one thread, so a seed gives the same base bit
// for bit. Looking down y, a slice 1.2 d thick of a packing at phi ~ 0.6 holds ~1.4 centres per
// d^2 with hard-core exclusion, which leaves no hole wider than ~1 d (the test samples this).
#pragma once

#include <cstdint>

#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

struct BumpyBaseSettings {
  double lx = 20.0;  // periodic lengths of the chute, d_S
  double lz = 20.0;
  double diameter = 1.0;         // the base grains' diameter (d_S)
  double thickness = 1.2;        // slice thickness, d_S [paper]
  double fill_height = 12.0;     // initial column height of the random grains above the floor
  double fill_fraction = 0.3;    // packing fraction of the random initial column
  double slice_height = 2.0;     // lowest y_0 above the temporary floor
  double settle_speed = 0.02;    // stop settling when max |v| is below this (sqrt(g d_S))
  double max_settle_time = 6.0;  // sqrt(d_S / g)
  double slice_scan = 1.0;       // candidate y_0 from slice_height to slice_height + this
  double slice_step = 0.05;      // in steps of this
  std::uint64_t seed = 1;
  int type = 1;  // ParticleStore type of the base grains
};

// Validates the settings (std::invalid_argument: lengths below 2 d, where the neighbour search's
// minimum image fails, non-positive sizes, a slice that does not fit in the column).
// Returns the frozen base grains, centres with y in [0, thickness), x in [0, lx), z in [0, lz).
ParticleStore make_bumpy_base(const BumpyBaseSettings& settings);

// Looking down y: the largest horizontal distance from a point of a grid of spacing `grid` over
// the periodic cell to the nearest grain centre (the radius of the widest hole a grain above
// could sink into).
double widest_gap(const ParticleStore& base, double lx, double lz, double grid = 0.1);

// Appends the grains of `base` to `particles` (frozen, same type), shifted up by `y_offset`.
void append_particles(ParticleStore& particles, const ParticleStore& base, double y_offset = 0.0);

}  // namespace segrheo::dem
