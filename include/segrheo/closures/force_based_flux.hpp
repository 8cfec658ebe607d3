// ForceBasedFlux: the segregation velocity of Tripathi, Kumar, Nema & Khakhar,
// PRE 103, L031301 (2021), Eq. 5 with a concentration-dependent alpha(f):
//   v_L = alpha(f) m_L g cos(theta) / (c pi eta d_L),   alpha0 = m_N / m_L - 1,
// with the large species' particle density R rho_S (R = 1 in the paper), m_L = R r^3 m_S and
// d_L = r d_S, so that in the paper's units
//   v_L = alpha(f) R r^2 cos(theta) / (c pi eta).
// m_N(r) is the bed's property (the neutral mass of a size-r intruder among small grains), so a
// large species whose mass R r^3 equals it does not segregate: size and density effects balance.
#pragma once

#include "segrheo/closures/alpha_profile.hpp"
#include "segrheo/closures/segregation_flux.hpp"

namespace segrheo {

class ForceBasedFlux final : public SegregationFlux {
 public:
  ForceBasedFlux(const ParameterSet& parameters, const CaseContext& context);
  static ClosureSpec spec();

  // speed = alpha0 R r^2 cos(theta) / (c pi eta); mobility: donor 1 + k f (quadratic) or 1,
  // acceptor 1 - f (linear, quadratic) or 1 (constant alpha: the flux does not vanish at f = 1).
  [[nodiscard]] double speed(const FlowConditions& flow) const override;
  [[nodiscard]] FlowSensitivity speed_sensitivity(const FlowConditions& flow) const override;
  [[nodiscard]] MobilityFactors mobility(double f) const override;

  [[nodiscard]] const AlphaProfile& alpha() const { return alpha_; }
  [[nodiscard]] double drag_coefficient() const { return drag_coefficient_; }
  [[nodiscard]] double neutral_mass() const { return neutral_mass_; }
  [[nodiscard]] double size_ratio() const { return size_ratio_; }
  [[nodiscard]] double density_ratio() const { return density_ratio_; }

 private:
  double neutral_mass_;
  double drag_coefficient_;
  double size_ratio_;
  double density_ratio_;
  AlphaProfile alpha_;
};

}  // namespace segrheo
