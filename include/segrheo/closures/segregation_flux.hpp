// Interface of a segregation closure: the segregation velocity v_L of the large species, so that
// the segregation flux is f v_L (physics.md section 2).
#pragma once

#include "segrheo/closures/parameters.hpp"

namespace segrheo {

// Local flow state a segregation velocity may depend on (units d_S, m_S, m_S g; g = 1).
struct FlowConditions {
  double cos_theta = 1.0;
  double viscosity = 0.0;   // eta = |tau| / gammadot, in m_S / (d_S sqrt(d_S / g))
  double shear_rate = 0.0;  // gammadot, in sqrt(g / d_S)
};

class SegregationFlux {
 public:
  virtual ~SegregationFlux() = default;
  // v_L (in sqrt(g d_S), positive upwards) and dv_L/df at fixed flow conditions.
  [[nodiscard]] virtual ValueDerivative velocity(double f, const FlowConditions& flow) const = 0;
};

}  // namespace segrheo
