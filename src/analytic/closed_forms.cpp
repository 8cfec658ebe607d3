#include "segrheo/analytic/closed_forms.hpp"

#include <cmath>

#include "segrheo/closures/force_based_flux.hpp"
#include "segrheo/closures/shear_scaled_diffusivity.hpp"

namespace segrheo {

namespace {

// Eq. 7 and its constant/linear-alpha analogues (docs/theory.md, "Closed form"): the force-based
// flux balanced by shear-scaled diffusion, A = alpha0 cot(theta) / (6 b c phi).
ClosedForm force_based_shear_scaled() {
  ClosedForm f;
  f.segregation = "force_based";
  f.diffusion = "shear_scaled";
  f.equation = "Eq. 7";
  f.segregation_number = [](const Case& c, double phi) {
    const ForceBasedFlux flux(c.segregation.parameters, c.context());
    const ShearScaledDiffusivity diffusion(c.diffusion.parameters, c.context());
    return flux.alpha().alpha0() / (std::tan(c.flow.inclination_rad()) * 6.0 * diffusion.b() *
                                    flux.drag_coefficient() * phi);
  };
  f.concentration = [](const Case& c, double a, double mean_f) {
    const ForceBasedFlux flux(c.segregation.parameters, c.context());
    return SteadyConcentration(flux.alpha().kind(), flux.alpha().k(), c.mixture.size_ratio, a,
                               mean_f);
  };
  f.parameters = [](const Case& c) {
    const ForceBasedFlux flux(c.segregation.parameters, c.context());
    return std::vector<SummaryItem>{{"alpha0", flux.alpha().alpha0(), "1", "m_N/m_L - 1"}};
  };
  return f;
}

const std::vector<ClosedForm>& closed_forms() {
  static const std::vector<ClosedForm> forms = {force_based_shear_scaled()};
  return forms;
}

}  // namespace

const ClosedForm* find_closed_form(const Case& c) {
  // Every entry assumes equal densities: a pressure linear in depth.
  if (c.mixture.density_ratio != 1.0) return nullptr;
  if (c.mixture.multicomponent()) return nullptr;  // every entry is binary
  for (const auto& f : closed_forms())
    if (f.segregation == c.segregation.model && f.diffusion == c.diffusion.model) return &f;
  return nullptr;
}

std::string closed_form_pairs() {
  std::string out;
  for (const auto& f : closed_forms()) {
    if (!out.empty()) out += ", ";
    out += f.segregation + " + " + f.diffusion;
  }
  return out;
}

}  // namespace segrheo
