#include "segrheo/dem/velocity_verlet.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "segrheo/dem/for_each_grain.hpp"

namespace segrheo::dem {

VelocityVerlet::VelocityVerlet(double dt) : dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("VelocityVerlet: dt = " + std::to_string(dt) +
                                ". Violated constraint: dt > 0");
  }
}

void VelocityVerlet::initial_integrate(ParticleStore& particles, int threads) const {
  const double half = 0.5 * dt_;
  const auto x = particles.position();
  const auto v = particles.velocity();
  const auto w = particles.angular_velocity();
  const auto f = particles.force();
  const auto t = particles.torque();
  const auto inv_m = particles.inverse_mass();
  const auto inv_inertia = particles.inverse_inertia();
  const auto frozen = particles.frozen();
  const auto kick_drift = [&](std::size_t i) {
    if (frozen[i] != 0) return;
    v[i] += (half * inv_m[i]) * f[i];
    w[i] += (half * inv_inertia[i]) * t[i];
    x[i] += dt_ * v[i];
  };
  for_each_grain(particles.size(), threads, kick_drift);
}

void VelocityVerlet::final_integrate(ParticleStore& particles, int threads) const {
  const double half = 0.5 * dt_;
  const auto v = particles.velocity();
  const auto w = particles.angular_velocity();
  const auto f = particles.force();
  const auto t = particles.torque();
  const auto inv_m = particles.inverse_mass();
  const auto inv_inertia = particles.inverse_inertia();
  const auto frozen = particles.frozen();
  const auto kick = [&](std::size_t i) {
    if (frozen[i] != 0) return;
    v[i] += (half * inv_m[i]) * f[i];
    w[i] += (half * inv_inertia[i]) * t[i];
  };
  for_each_grain(particles.size(), threads, kick);
}

}  // namespace segrheo::dem
