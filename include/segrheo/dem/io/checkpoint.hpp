// Checkpoint: the whole state a DEM step depends on, in a binary file, so that a run split in
// two with a checkpoint in between continues bit for bit like the uninterrupted run (on one
// thread).
//
// Saved: the step counter; dt, skin and incline (checked against the settings on reading, since a
// different value would change the trajectory); the box; every grain's position, velocity, angular
// velocity, force and torque (velocity Verlet's first half kick uses the forces of the previous
// step, so they are state, not something to recompute), radius, mass, type, frozen flag and id
// (the grains' order in memory, which the spatial sorts change); the neighbour list with its
// reference positions (the summation order of the forces and the moment of the next rebuild both
// depend on it); and the shear history of every listed pair.
//
// Layout (native byte order and doubles; a marker detects a foreign byte order):
//   "SEGRHEO-DEM-CKPT" (16 bytes), u32 version = 2, u32 0x01020304,
//   i64 step, f64 dt, f64 skin, f64 incline, f64 lengths[3], u8 periodic[3],
//   u64 N, then per quantity the N values: position, velocity, angular velocity, force, torque
//   (3 f64 each), radius, mass, inertia (f64), type (i32), frozen (u8), id (u64; not in version
//   1, which is still read, with id = index),
//   i64 list builds, i32 offsets[N + 1], u64 P, i32 partners[P], reference positions (N x 3 f64),
//   shear (P x 3 f64), "END." (4 bytes).
// The settings themselves (contact law, threads) are not saved: the case provides them again.
#pragma once

#include <iosfwd>
#include <string>

#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {

void write_checkpoint(std::ostream& out, const Simulation& simulation);
// Writes PATH.tmp and renames it to PATH, so a run killed while writing keeps the previous file.
void write_checkpoint(const std::string& path, const Simulation& simulation);

// Throws std::runtime_error for a file that is truncated, not a checkpoint, of another version or
// byte order, or saved with another dt, skin or incline than `settings`.
Simulation read_checkpoint(std::istream& in, const SimulationSettings& settings);
Simulation read_checkpoint(const std::string& path, const SimulationSettings& settings);

// The reader, a friend of Simulation (it restores a state without the setup).
class CheckpointReader {
 public:
  static Simulation read(std::istream& in, const SimulationSettings& settings);
};

}  // namespace segrheo::dem
