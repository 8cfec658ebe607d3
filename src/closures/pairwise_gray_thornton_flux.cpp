#include "segrheo/closures/pairwise_gray_thornton_flux.hpp"

#include <limits>
#include <stdexcept>

#include "segrheo/closures/gray_thornton_flux.hpp"

namespace segrheo {

PairwiseGrayThorntonFlux::PairwiseGrayThorntonFlux(const ParameterSet& /*segregation*/,
                                                   const CaseContext& context) {
  for (const SpeciesPair& sp : context.pairs) {
    if (sp.larger >= context.composition.size() || sp.smaller >= context.composition.size())
      throw std::invalid_argument("the pairwise Gray-Thornton flux: a pair names no species");
    pairs_.push_back({sp.larger, sp.smaller});
    speed_.push_back(sp.value("segregation_speed", std::numeric_limits<double>::quiet_NaN()));
  }
}

ClosureSpec PairwiseGrayThorntonFlux::spec() {
  ClosureSpec s = GrayThorntonFlux::spec();
  s.summary =
      "pair by pair, species i's flux sum_j S_ij f_i f_j (Gray & Ancey 2011, the multi-component "
      "Gray & Thornton 2005): constant pair speeds, usually with diffusion model constant";
  s.pair_parameters = {real_parameter(
      "segregation_speed", "sqrt(g d_S)",
      "S_ij, the speed at which the pair's larger species rises through the smaller [no universal "
      "value: fitted per flow, Gray & Ancey 2011]",
      Bound{0.0, true})};
  return s;
}

}  // namespace segrheo
