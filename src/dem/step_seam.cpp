#include "segrheo/dem/step_seam.hpp"

namespace segrheo::dem {

bool close_and_open_step(ParticleStore& particles, std::size_t begin, std::size_t end,
                         const Gravity& gravity, const VelocityVerlet& integrator,
                         const NeighbourList& list) {
  const double dt = integrator.dt();
  const double half = 0.5 * dt;
  const auto x = particles.position();
  const auto v = particles.velocity();
  const auto w = particles.angular_velocity();
  const auto f = particles.force();
  const auto t = particles.torque();
  const auto mass = particles.mass();
  const auto inv_m = particles.inverse_mass();
  const auto inv_inertia = particles.inverse_inertia();
  const auto frozen = particles.frozen();
  const auto reference = list.reference_positions();
  const Vec3 g = gravity.acceleration();
  const double limit2 = list.rebuild_distance2();
  bool moved = reference.size() != x.size();
  for (std::size_t i = begin; i < end; ++i) {
    if (frozen[i] == 0) {
      // Locals, so that the compiler keeps them in registers (the arrays may alias, as far as it
      // knows); the operations are those of the separate passes, in their order.
      Vec3 fi = f[i];
      fi += mass[i] * g;  // Gravity::add
      const double kick = half * inv_m[i];
      const double spin = half * inv_inertia[i];
      const Vec3 ti = t[i];
      Vec3 vi = v[i];
      Vec3 wi = w[i];
      vi += kick * fi;  // VV2
      wi += spin * ti;
      vi += kick * fi;  // VV1 of the next step
      wi += spin * ti;
      const Vec3 xi = x[i] + dt * vi;
      v[i] = vi;
      w[i] = wi;
      x[i] = xi;
    }
    // Written as !(d2 <= limit) so that a NaN position also asks for the rebuild (and the check).
    if (!moved && !(norm2(x[i] - reference[i]) <= limit2)) moved = true;
    f[i] = Vec3{};
    t[i] = Vec3{};
  }
  return moved;
}

}  // namespace segrheo::dem
