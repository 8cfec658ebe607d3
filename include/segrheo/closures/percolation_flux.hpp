// PercolationFlux: the shear-driven percolation velocity of Fan, Schlick, Umbanhowar, Ottino &
// Lueptow, JFM 741, 252 (2014) and Schlick, Fan, Isner, Umbanhowar, Ottino & Lueptow, AIChE J. 61,
// 1524 (2015): the large grains rise relative to the small at
//   v_L = S gammadot (1 - f),   S = C_s d_S ln(r),   C_s = 0.26 (their DEM fit),
// so that J_seg = S gammadot f (1 - f). With D = b gammadot d_mix^2 (shear_scaled, b = 0.042 in
// the same papers) the shear rate cancels from the steady balance: the profile depends on neither
// the inclination nor the rheology (docs/theory.md, "Other flux models").
#pragma once

#include "segrheo/closures/segregation_flux.hpp"

namespace segrheo {

class PercolationFlux final : public SegregationFlux {
 public:
  PercolationFlux(const ParameterSet& parameters, const CaseContext& context);
  static ClosureSpec spec();

  // speed = C_s ln(r) gammadot; mobility: donor 1, acceptor 1 - f.
  [[nodiscard]] double speed(const FlowConditions& flow) const override;
  [[nodiscard]] FlowSensitivity speed_sensitivity(const FlowConditions& flow) const override;
  [[nodiscard]] MobilityFactors mobility(double f) const override;

 private:
  double s_;  // C_s ln(r), in d_S
};

}  // namespace segrheo
