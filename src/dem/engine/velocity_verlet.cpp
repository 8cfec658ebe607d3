#include "segrheo/dem/engine/velocity_verlet.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace segrheo::dem {

VelocityVerlet::VelocityVerlet(double dt) : dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("VelocityVerlet: dt = " + std::to_string(dt) +
                                ". Violated constraint: dt > 0");
  }
}

void VelocityVerlet::initial_integrate(ParticleStore& particles, std::size_t begin,
                                       std::size_t end) const {
  const double half = 0.5 * dt_;
  const auto x = particles.position();
  const auto v = particles.velocity();
  const auto w = particles.angular_velocity();
  const auto f = particles.force();
  const auto t = particles.torque();
  const auto inv_m = particles.inverse_mass();
  const auto inv_inertia = particles.inverse_inertia();
  const auto frozen = particles.frozen();
  for (std::size_t i = begin; i < end; ++i) {
    if (frozen[i] != 0) continue;
    v[i] += (half * inv_m[i]) * f[i];
    w[i] += (half * inv_inertia[i]) * t[i];
    x[i] += dt_ * v[i];
  }
}

void VelocityVerlet::final_integrate(ParticleStore& particles, std::size_t begin,
                                     std::size_t end) const {
  const double half = 0.5 * dt_;
  const auto v = particles.velocity();
  const auto w = particles.angular_velocity();
  const auto f = particles.force();
  const auto t = particles.torque();
  const auto inv_m = particles.inverse_mass();
  const auto inv_inertia = particles.inverse_inertia();
  const auto frozen = particles.frozen();
  for (std::size_t i = begin; i < end; ++i) {
    if (frozen[i] != 0) continue;
    v[i] += (half * inv_m[i]) * f[i];
    w[i] += (half * inv_inertia[i]) * t[i];
  }
}

}  // namespace segrheo::dem
