// The volume-averaged grain diameter of the mixture, d_mix = f d_L + (1 - f) d_S = 1 + (r - 1) f
// in units of d_S (docs/theory.md, "Closures"): the length of the diffusivity D = b d_mix^2
// gammadot (Fan et al. 2015) and of the inertial number.
#pragma once

namespace segrheo {

constexpr double volume_mean_diameter(double large_fraction, double size_ratio) {
  return 1.0 + (size_ratio - 1.0) * large_fraction;
}

}  // namespace segrheo
