// Interface of a dense-flow rheology: the friction law mu(I) and the dilatancy law phi(I).
// The inertial number uses a mixture mean diameter, I = gammadot d_mix / sqrt(P / rho_p).
#pragma once

#include "segrheo/closures/parameters.hpp"

namespace segrheo {

class Rheology {
 public:
  virtual ~Rheology() = default;
  // mu(I) and dmu/dI, for I >= 0.
  [[nodiscard]] virtual ValueDerivative friction(double inertial_number) const = 0;
  // The I at which mu(I) = mu; defined only for static_friction() < mu < limiting_friction().
  // Throws std::domain_error outside that range.
  [[nodiscard]] virtual double inertial_number_at(double mu) const = 0;
  // phi(I) and dphi/dI.
  [[nodiscard]] virtual ValueDerivative packing_fraction(double inertial_number) const = 0;
  [[nodiscard]] virtual double static_friction() const = 0;    // mu(I -> 0)
  [[nodiscard]] virtual double limiting_friction() const = 0;  // mu(I -> infinity)
  // The mean diameter (in d_S) that enters I, and its derivative in f; f = large volume fraction.
  [[nodiscard]] virtual ValueDerivative inertial_diameter(double f, double size_ratio) const = 0;
};

}  // namespace segrheo
