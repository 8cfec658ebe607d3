#include "segrheo/dem/protocol/intruder_hold.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace segrheo::dem {

IntruderHold::IntruderHold(std::vector<std::size_t> intruders, const IntruderHoldSettings& s)
    : ids_(std::move(intruders)), settings_(s) {
  if (ids_.empty()) throw std::invalid_argument("IntruderHold: no intruders");
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!non_negative(s.tether_stiffness) || !non_negative(s.repulsion_range) ||
      !non_negative(s.repulsion_stiffness) || !std::isfinite(s.tether_height)) {
    throw std::invalid_argument("IntruderHold: stiffnesses and range must be finite and >= 0");
  }
}

void IntruderHold::operator()(ParticleStore& particles, const Box& box) const {
  const auto x = particles.position();
  auto f = particles.force();
  for (const std::size_t id : ids_) {
    const std::size_t i = particles.index_of(id);
    f[i].y -= settings_.tether_stiffness * (x[i].y - settings_.tether_height);  // (IH1)
  }
  const double range = settings_.repulsion_range;
  for (std::size_t a = 0; a < ids_.size(); ++a) {
    for (std::size_t b = a + 1; b < ids_.size(); ++b) {
      const std::size_t i = particles.index_of(ids_[a]), j = particles.index_of(ids_[b]);
      const Vec3 r = box.minimum_image(x[i] - x[j]);
      const double distance = std::sqrt(norm2(r));
      if (!(distance < range) || distance == 0.0) continue;
      const Vec3 push = (settings_.repulsion_stiffness * (range - distance) / distance) * r;
      f[i] += push;  // (IH2)
      f[j] -= push;
    }
  }
}

}  // namespace segrheo::dem
