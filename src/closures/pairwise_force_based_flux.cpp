#include "segrheo/closures/pairwise_force_based_flux.hpp"

#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "segrheo/closures/force_based_flux.hpp"

namespace segrheo {

PairwiseForceBasedFlux::PairwiseForceBasedFlux(const ParameterSet& segregation,
                                               const CaseContext& context) {
  const std::string alpha = segregation.choice("alpha");
  if (alpha != "linear" && alpha != "quadratic")
    throw std::invalid_argument("the pairwise force-based flux takes alpha: linear or quadratic");
  const double c = segregation.real("drag_coefficient");
  const Composition& composition = context.composition;
  for (const SpeciesPair& sp : context.pairs) {
    if (sp.larger >= composition.size() || sp.smaller >= composition.size())
      throw std::invalid_argument("the pairwise force-based flux: a pair names no species");
    const double m_i = composition.mass(sp.larger), m_j = composition.mass(sp.smaller);
    const double neutral_mass = sp.value("neutral_mass", std::numeric_limits<double>::quiet_NaN());
    const double alpha0 = neutral_mass * m_j / m_i - 1.0;
    const double drag = sp.value("drag_coefficient", c);
    pairs_.push_back({sp.larger, sp.smaller});
    scale_.push_back(alpha0 * m_i / (drag * std::numbers::pi * composition[sp.larger].diameter));
    k_.push_back(alpha == "quadratic" ? sp.value("k", 0.0) : 0.0);
  }
}

// The section's keys are the binary flux's (its drag_coefficient the default c of every pair);
// m_N and k are each pair's. The binary spec's check, given a pair as a binary mixture of its bed
// and intruder, is the pair's check (m_N in the bed grain's mass, r and R the pair's ratios).
ClosureSpec PairwiseForceBasedFlux::spec() {
  ClosureSpec s = ForceBasedFlux::spec();
  ParameterSpec k = real_parameter("k", "1", "the pair's k in alpha = alpha0 (1 - f_i)(1 + k f_i)");
  k.only_with = {"alpha=quadratic"};
  ParameterSpec drag = real_parameter(
      "drag_coefficient", "1", "the pair's own c (default: the section's)", Bound{0.0, true});
  drag.required = false;
  s.pair_parameters = {
      real_parameter("neutral_mass", "m_j",
                     "m_N of an intruder of the larger species in a bed of the smaller, in units "
                     "of the bed grain's mass",
                     Bound{0.0, true}),
      k, drag};
  return s;
}

}  // namespace segrheo
