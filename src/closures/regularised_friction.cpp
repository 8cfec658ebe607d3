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

StressViscosity RegularisedFriction::operator()(double g, double p, double d,
                                                double particle_density) const {
  const double mu_s = rheology_.static_friction();
  const double scale = d / std::sqrt(p / particle_density);  // I = |gammadot| scale
  const double inertial = std::abs(g) * scale;
  // (mu(I) - mu_s) / I, with its limit mu'(0) as I -> 0.
  const double rate_part = inertial > 1e-10 ? (rheology_.friction(inertial).value - mu_s) / inertial
                                            : rheology_.friction(0.0).derivative;
  const double viscosity =
      p * (mu_s / std::sqrt(g * g + shear_rate_r_ * shear_rate_r_) + rate_part * scale);
  return {viscosity * g, viscosity};
}

StressViscositySensitivity RegularisedFriction::sensitivity(double g, double p, double d,
                                                            double particle_density) const {
  const double mu_s = rheology_.static_friction();
  const double scale = d / std::sqrt(p / particle_density);
  const double inertial = std::abs(g) * scale;
  // rate_part = (mu(I) - mu_s) / I and its derivative in I, with their I -> 0 limits mu'(0) and
  // mu''(0) / 2 (taken by a difference of mu' over the small I where the quotient cancels).
  double rate_part = 0.0, rate_slope = 0.0;
  if (inertial > 1e-6) {
    const ValueDerivative mu = rheology_.friction(inertial);
    rate_part = (mu.value - mu_s) / inertial;
    rate_slope = (mu.derivative - rate_part) / inertial;
  } else {
    const double i0 = 1e-6;
    const ValueDerivative at0 = rheology_.friction(0.0), at1 = rheology_.friction(i0);
    rate_part = at0.derivative + 0.5 * (at1.derivative - at0.derivative) / i0 * inertial;
    rate_slope = 0.5 * (at1.derivative - at0.derivative) / i0;
  }
  const double root = std::sqrt(g * g + shear_rate_r_ * shear_rate_r_);
  const double sign = g > 0.0 ? 1.0 : (g < 0.0 ? -1.0 : 0.0);
  StressViscositySensitivity out;
  out.viscosity = p * (mu_s / root + rate_part * scale);
  out.stress = out.viscosity * g;
  out.viscosity_shear_rate =
      p * (-mu_s * g / (root * root * root) + rate_slope * sign * scale * scale);
  out.viscosity_diameter = p * (rate_slope * std::abs(g) * scale + rate_part) * scale / d;
  // eta = P (mu_s / root + rate_part(I) scale) with scale and I both ~ P^{-1/2}.
  out.viscosity_pressure = out.viscosity / p - 0.5 * out.viscosity_diameter * d / p;
  return out;
}

}  // namespace segrheo
