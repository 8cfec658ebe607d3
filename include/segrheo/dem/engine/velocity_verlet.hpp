// VelocityVerlet: the time integrator of LAMMPS's fix nve/sphere, for translation and rotation of
// spheres (no orientation is tracked). One step of length dt is
//
//   initial_integrate:  v += (dt/2) F/m,  w += (dt/2) T/I,  x += dt v           (VV1)
//   (forces F, T recomputed at the new positions, with the half-step velocities)
//   final_integrate:    v += (dt/2) F/m,  w += (dt/2) T/I                        (VV2)
//
// Frozen grains are skipped: they keep their position and (zero) velocity. The integrator never
// computes forces; the caller runs the force classes between the two halves. Each grain's update
// is independent of the others', so threaded callers (Simulation::run) give each thread a range
// [begin, end) of grains, with results identical to one thread.
#pragma once

#include <cstddef>

#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

class VelocityVerlet {
 public:
  explicit VelocityVerlet(double dt);  // throws std::invalid_argument unless dt > 0

  [[nodiscard]] double dt() const { return dt_; }
  void initial_integrate(ParticleStore& particles) const {
    initial_integrate(particles, 0, particles.size());
  }
  void final_integrate(ParticleStore& particles) const {
    final_integrate(particles, 0, particles.size());
  }
  void initial_integrate(ParticleStore& particles, std::size_t begin,
                         std::size_t end) const;  // (VV1)
  void final_integrate(ParticleStore& particles, std::size_t begin,
                       std::size_t end) const;  // (VV2)

 private:
  double dt_;
};

}  // namespace segrheo::dem
