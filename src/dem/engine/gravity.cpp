#include "segrheo/dem/engine/gravity.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace segrheo::dem {

Gravity::Gravity(double incline_radians, double g)
    : incline_(incline_radians),
      acceleration_{g * std::sin(incline_radians), -g * std::cos(incline_radians), 0.0} {
  if (!std::isfinite(incline_radians) || !std::isfinite(g)) {
    throw std::invalid_argument("Gravity: incline = " + std::to_string(incline_radians) +
                                ", g = " + std::to_string(g) + ". Violated constraint: finite");
  }
}

Gravity Gravity::from_degrees(double incline_degrees, double g) {
  return Gravity(incline_degrees * std::numbers::pi / 180.0, g);
}

void Gravity::add(ParticleStore& particles, std::size_t begin, std::size_t end) const {
  const auto force = particles.force();
  const auto mass = particles.mass();
  const auto frozen = particles.frozen();
  const Vec3 g = acceleration_;
  for (std::size_t i = begin; i < end; ++i) {
    if (frozen[i] == 0) force[i] += mass[i] * g;
  }
}

}  // namespace segrheo::dem
