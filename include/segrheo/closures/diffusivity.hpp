// Interface of a diffusivity closure D(f, gammadot) for the large-species transport.
#pragma once

#include "segrheo/closures/parameters.hpp"

namespace segrheo {

class Diffusivity {
 public:
  virtual ~Diffusivity() = default;
  // D (in d_S sqrt(g d_S)) and dD/df at large volume fraction f and shear rate gammadot
  // (in sqrt(g/d_S)).
  [[nodiscard]] virtual ValueDerivative diffusivity(double f, double shear_rate) const = 0;
  // dD/dgammadot at f and gammadot (for the solvers' exact Jacobian).
  [[nodiscard]] virtual double shear_rate_derivative(double f, double shear_rate) const = 0;
};

}  // namespace segrheo
