#include "segrheo/closures/pairwise_force_based_flux.hpp"

#include <numbers>
#include <stdexcept>

namespace segrheo {

PairwiseForceBasedFlux::PairwiseForceBasedFlux(const Mixture& mixture,
                                               const ParameterSet& segregation) {
  const std::string alpha = segregation.choice("alpha");
  if (alpha != "linear" && alpha != "quadratic")
    throw std::invalid_argument("the pairwise force-based flux takes alpha: linear or quadratic");
  const double c = segregation.real("drag_coefficient");
  for (const SpeciesPair& sp : mixture.pairs) {
    const Species& i = mixture.species.at(sp.larger);
    const Species& j = mixture.species.at(sp.smaller);
    const double m_i = i.density * i.diameter * i.diameter * i.diameter;
    const double m_j = j.density * j.diameter * j.diameter * j.diameter;
    const double alpha0 = sp.neutral_mass * m_j / m_i - 1.0;
    const double drag = sp.drag_coefficient > 0.0 ? sp.drag_coefficient : c;
    pairs_.push_back({sp.larger, sp.smaller, alpha0 * m_i / (drag * std::numbers::pi * i.diameter),
                      alpha == "quadratic" ? sp.k : 0.0});
  }
}

}  // namespace segrheo
