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

#include "segrheo/closures/parameters.hpp"
#include "segrheo/closures/segregation_flux.hpp"
#include "segrheo/model/case.hpp"

namespace segrheo {

class PairwiseForceBasedFlux {
 public:
  struct Pair {
    std::size_t intruder = 0, bed = 0;  // indices into Mixture::species
    double scale = 0.0;                 // alpha0 m_i / (c pi d_i), in m_S / d_S
    double k = 0.0;
  };
  // From the mixture's species and pairs and the segregation section's drag_coefficient and
  // alpha (linear or quadratic). Throws std::invalid_argument for an unusable choice.
  PairwiseForceBasedFlux(const Mixture& mixture, const ParameterSet& segregation);

  [[nodiscard]] const std::vector<Pair>& pairs() const { return pairs_; }
  // s_ij of pair p at the intruder's fraction f_i, in sqrt(g d_S) (upwards).
  [[nodiscard]] double speed(std::size_t pair, double f_intruder,
                             const FlowConditions& flow) const {
    const Pair& p = pairs_[pair];
    return p.scale * flow.cos_theta / flow.viscosity * (1.0 + p.k * f_intruder);
  }

 private:
  std::vector<Pair> pairs_;
};

}  // namespace segrheo
