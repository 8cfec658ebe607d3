// Gravity: the body force m g on every mobile grain, tilted with the chute. With x downslope and
// y normal to the base of an incline at angle theta, g = g (sin theta, -cos theta, 0)
// (docs/theory.md, "Units and coordinates"; g = 1 in the DEM's units). Like a LAMMPS "fix
// gravity", it only adds forces.
#pragma once

#include <cstddef>

#include "segrheo/dem/engine/particle_store.hpp"
#include "segrheo/dem/engine/vec3.hpp"

namespace segrheo::dem {

class Gravity {
 public:
  explicit Gravity(double incline_radians = 0.0, double g = 1.0);
  static Gravity from_degrees(double incline_degrees, double g = 1.0);

  [[nodiscard]] const Vec3& acceleration() const { return acceleration_; }
  [[nodiscard]] double incline() const { return incline_; }
  void add(ParticleStore& particles) const { add(particles, 0, particles.size()); }
  // Grains [begin, end) only (one thread's share in Simulation::run).
  void add(ParticleStore& particles, std::size_t begin, std::size_t end) const;

 private:
  double incline_;
  Vec3 acceleration_;
};

}  // namespace segrheo::dem
