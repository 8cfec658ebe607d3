#include "segrheo/dem/engine/box.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace segrheo::dem {

Box::Box(const Vec3& lengths, const std::array<bool, 3>& periodic)
    : lengths_(lengths), periodic_(periodic) {
  for (int a = 0; a < 3; ++a) {
    if (!periodic_[static_cast<unsigned>(a)]) {
      lengths_[a] = 0.0;
    } else if (!(lengths_[a] > 0.0) || !std::isfinite(lengths_[a])) {
      throw std::invalid_argument("Box: length[" + std::to_string(a) +
                                  "] = " + std::to_string(lengths_[a]) +
                                  ". Violated constraint: a periodic length > 0");
    }
    half_[a] = 0.5 * lengths_[a];
  }
}

Box Box::chute(double lx, double lz) { return Box({lx, 0.0, lz}, {true, false, true}); }

Box Box::fully_periodic(double lx, double ly, double lz) {
  return Box({lx, ly, lz}, {true, true, true});
}

Vec3 Box::wrap(Vec3 x) const {
  for (int a = 0; a < 3; ++a) {
    if (!periodic_[static_cast<unsigned>(a)]) continue;
    const double length = lengths_[a];
    double c = x[a] - length * std::floor(x[a] / length);
    // floor() leaves c in [0, L] in exact arithmetic, but a tiny negative x rounds to c == L.
    if (c >= length) c -= length;
    if (c < 0.0) c = 0.0;
    x[a] = c;
  }
  return x;
}

void Box::wrap(std::span<Vec3> positions) const {
  for (Vec3& x : positions) x = wrap(x);
}

}  // namespace segrheo::dem
