// The Gray & Thornton flux of a mixture of three or more species, pair by pair: the multi-component
// form of Gray & Ancey, JFM 678, 535 (2011), in which species i has the segregation flux
// sum_j S_ij f_i f_j with constant, antisymmetric pair speeds S_ij = -S_ji (i the larger species
// of the pair rises through j at S_ij (1 - f_i) where only the two are present). With one constant
// D for every pair (Gray & Chugunov 2006; diffusion model "constant") their diffusive fluxes sum
// to -D df_i/dy, the one diffusivity of this solver. Two species: the binary J_seg = S f (1 - f).
#pragma once

#include <cstddef>
#include <vector>

#include "segrheo/closures/pair_segregation.hpp"
#include "segrheo/closures/parameters.hpp"

namespace segrheo {

class PairwiseGrayThorntonFlux final : public PairSegregation {
 public:
  // From each pair's segregation_speed S_ij (the context's pairs); the section has no keys of its
  // own. Throws std::invalid_argument for a pair that names no species.
  PairwiseGrayThorntonFlux(const ParameterSet& segregation, const CaseContext& context);
  // The binary flux's spec with segregation_speed given per pair.
  static ClosureSpec spec();
  [[nodiscard]] const std::vector<PairOfSpecies>& pairs() const override { return pairs_; }
  [[nodiscard]] double speed(std::size_t pair, double /*f_intruder*/,
                             const FlowConditions& /*flow*/) const override {
    return speed_[pair];
  }

 private:
  std::vector<PairOfSpecies> pairs_;
  std::vector<double> speed_;  // S_ij, sqrt(g d_S)
};

}  // namespace segrheo
