#include "segrheo/closures/registry.hpp"

#include "segrheo/closures/constant_diffusivity.hpp"
#include "segrheo/closures/force_based_flux.hpp"
#include "segrheo/closures/gray_thornton_flux.hpp"
#include "segrheo/closures/mixture_mu_i.hpp"
#include "segrheo/closures/pairwise_force_based_flux.hpp"
#include "segrheo/closures/pairwise_gray_thornton_flux.hpp"
#include "segrheo/closures/percolation_flux.hpp"
#include "segrheo/closures/shear_scaled_diffusivity.hpp"
#include "segrheo/closures/two_term_flux.hpp"

namespace segrheo {

const ClosureRegistry<SegregationFlux>& segregation_fluxes() {
  static const ClosureRegistry<SegregationFlux> registry({
      closure_entry<SegregationFlux, ForceBasedFlux>(),
      closure_entry<SegregationFlux, PercolationFlux>(),
      closure_entry<SegregationFlux, GrayThorntonFlux>(),
      closure_entry<SegregationFlux, GajjarGrayFlux>(),
      closure_entry<SegregationFlux, TwoTermFlux>(),
  });
  return registry;
}

const ClosureRegistry<PairSegregation>& pair_segregation_fluxes() {
  static const ClosureRegistry<PairSegregation> registry({
      closure_entry<PairSegregation, PairwiseForceBasedFlux>(),
      closure_entry<PairSegregation, PairwiseGrayThorntonFlux>(),
  });
  return registry;
}

const ClosureRegistry<Diffusivity>& diffusivities() {
  static const ClosureRegistry<Diffusivity> registry({
      closure_entry<Diffusivity, ShearScaledDiffusivity>(),
      closure_entry<Diffusivity, ConstantDiffusivity>(),
  });
  return registry;
}

const ClosureRegistry<Rheology>& rheologies() {
  static const ClosureRegistry<Rheology> registry({
      closure_entry<Rheology, MixtureMuI>(),
  });
  return registry;
}

}  // namespace segrheo
