// RegularisedFriction: the shear stress of a mu(I) rheology with its yield (static-friction) part
// regularised at zero shear rate, for flows that start from rest, where eta = mu P / gammadot
// would be infinite (docs/theory.md, "Transient problem"). The Bercovier & Engelman (1980) form
// of the viscoplastic regularisation, applied to the static part only:
//   tau = P [ mu_s gammadot / sqrt(gammadot^2 + gammadot_r^2) + (mu(|I|) - mu_s) sign(gammadot) ],
//   I = |gammadot| d / sqrt(P / rho_p).
// The rate-dependent part mu(I) - mu_s vanishes linearly at I = 0 and needs no regularisation.
// Properties (tested): tau is odd and increasing in gammadot; eta = tau / gammadot is finite at
// gammadot = 0, eta(0) = P (mu_s / gammadot_r + mu'(0) d / sqrt(P / rho_p)); and for
// gammadot >> gammadot_r, tau = mu(I) P to a relative error of mu_s (gammadot_r / gammadot)^2 / (2
// mu).
#pragma once

#include "segrheo/closures/rheology.hpp"
#include "segrheo/units.hpp"

namespace segrheo {

struct StressViscosity {
  double stress = 0.0;     // tau, m_S g / d_S^2 (signed like gammadot)
  double viscosity = 0.0;  // eta = tau / gammadot > 0
};

// The same with the viscosity's partial derivatives, for the exact Jacobian of inertial runs.
struct StressViscositySensitivity {
  double stress = 0.0, viscosity = 0.0;
  double viscosity_shear_rate = 0.0;  // d eta / d gammadot (signed gammadot)
  double viscosity_diameter = 0.0;    // d eta / d d
  double viscosity_pressure = 0.0;    // d eta / d P (dilatant runs, where P is an unknown)
};

class RegularisedFriction {
 public:
  // gammadot_r > 0 in sqrt(g / d_S); the rheology must outlive this object.
  RegularisedFriction(const Rheology& rheology, double regularisation_shear_rate);

  // At shear rate g (signed), pressure p > 0, mixture diameter d and particle density rho_p (the
  // local mean of a mixture of densities; rho_S = 6/pi by default).
  [[nodiscard]] StressViscosity operator()(double g, double p, double d,
                                           double particle_density = kParticleDensity) const;
  [[nodiscard]] StressViscositySensitivity sensitivity(
      double g, double p, double d, double particle_density = kParticleDensity) const;

 private:
  const Rheology& rheology_;
  double shear_rate_r_;
};

}  // namespace segrheo
