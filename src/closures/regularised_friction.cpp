#include "segrheo/closures/regularised_friction.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "segrheo/units.hpp"

namespace segrheo {

namespace {}

RegularisedFriction::RegularisedFriction(const Rheology& rheology, double regularisation_shear_rate)
    : rheology_(rheology), shear_rate_r_(regularisation_shear_rate) {
  if (!(regularisation_shear_rate > 0.0))
    throw std::invalid_argument("RegularisedFriction: gammadot_r must be > 0");
}

StressViscosity RegularisedFriction::operator()(double g, double p, double d) const {
  const double mu_s = rheology_.static_friction();
  const double scale = d / std::sqrt(p / kParticleDensity);  // I = |gammadot| scale
  const double inertial = std::abs(g) * scale;
  // (mu(I) - mu_s) / I, with its limit mu'(0) as I -> 0.
  const double rate_part = inertial > 1e-10 ? (rheology_.friction(inertial).value - mu_s) / inertial
                                            : rheology_.friction(0.0).derivative;
  const double viscosity =
      p * (mu_s / std::sqrt(g * g + shear_rate_r_ * shear_rate_r_) + rate_part * scale);
  return {viscosity * g, viscosity};
}

}  // namespace segrheo
