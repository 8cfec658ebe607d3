// The force-based segregation of a mixture of three or more species, pair by pair (docs/theory.md,
// "Mixtures of N species"). Every pair of species exchanges as the binary theory's large grains
// rise through small ones (Tripathi et al. 2021, Eq. 5): the larger species i of the pair (the
// intruder) drifts through the smaller j (the bed) with
//   s_ij = alpha0_ij (1 + k_ij f_i) m_i g cos(theta) / (c pi eta d_i),
//   alpha0_ij = m_N,ij m_j / m_i - 1,   m = rho d^3 (in m_S),
// m_N,ij the neutral mass of an i intruder in a bed of j grains (in units of m_j, as the intruder
// protocol measures it), k_ij that pair's k (0 for alpha: linear) and c the pair's drag
// coefficient (the segregation section's unless the pair gives its own). The pair's flux is
// f_i f_j s_ij (pair_exchange_flux.hpp), so for two species it is the binary f v_L with
// alpha(f) = alpha0 (1 - f)(1 + k f). A construction that reduces to the binary model exactly, not
// the group's multicomponent model (arXiv 2606.01327), whose equations were not at hand.
#pragma once

#include <cstddef>
#include <vector>

#include "segrheo/closures/pair_segregation.hpp"
#include "segrheo/closures/parameters.hpp"

namespace segrheo {

class PairwiseForceBasedFlux final : public PairSegregation {
 public:
  // From the segregation section (drag_coefficient, alpha linear or quadratic), the composition
  // and the pairs of the context. Throws std::invalid_argument for an unusable choice.
  PairwiseForceBasedFlux(const ParameterSet& segregation, const CaseContext& context);
  // The binary force-based flux's spec (the section's keys), with neutral_mass, k and an optional
  // drag_coefficient per pair.
  static ClosureSpec spec();
  [[nodiscard]] const std::vector<PairOfSpecies>& pairs() const override { return pairs_; }
  [[nodiscard]] double speed(std::size_t pair, double f_intruder,
                             const FlowConditions& flow) const override {
    return scale_[pair] * flow.cos_theta / flow.viscosity * (1.0 + k_[pair] * f_intruder);
  }

 private:
  std::vector<PairOfSpecies> pairs_;
  std::vector<double> scale_;  // alpha0 m_i / (c pi d_i), in m_S / d_S
  std::vector<double> k_;
};

}  // namespace segrheo
