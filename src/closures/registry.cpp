#include "segrheo/closures/registry.hpp"

#include "segrheo/closures/force_based_flux.hpp"
#include "segrheo/closures/mixture_mu_i.hpp"
#include "segrheo/closures/percolation_flux.hpp"
#include "segrheo/closures/shear_scaled_diffusivity.hpp"

namespace segrheo {

const ClosureRegistry<SegregationFlux>& segregation_fluxes() {
  static const ClosureRegistry<SegregationFlux> registry({
      closure_entry<SegregationFlux, ForceBasedFlux>(),
      closure_entry<SegregationFlux, PercolationFlux>(),
  });
  return registry;
}

const ClosureRegistry<Diffusivity>& diffusivities() {
  static const ClosureRegistry<Diffusivity> registry({
      closure_entry<Diffusivity, ShearScaledDiffusivity>(),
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
