// The closed forms of the steady concentration profile, by the pair of closures they solve
// (segregation model, diffusion model, as named in the case file): the closed-form solver and
// the transient run's check against the closed form look a case up here instead of asking the
// closure objects what they are. A new model with a closed form adds one entry in
// closed_forms.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "segrheo/analytic/steady_concentration.hpp"
#include "segrheo/model/case.hpp"
#include "segrheo/model/profile.hpp"

namespace segrheo {

struct ClosedForm {
  std::string segregation, diffusion;  // the models it solves
  std::string equation;                // where it is derived, e.g. "Eq. 7"
  // The segregation number of the profile (Eq. 7's A) at the steady packing fraction phi.
  std::function<double(const Case&, double phi)> segregation_number;
  // The steady profile with segregation number a and depth-averaged large fraction mean_f.
  std::function<SteadyConcentration(const Case&, double a, double mean_f)> concentration;
  // Parameters of the form the summary reports (e.g. alpha0).
  std::function<std::vector<SummaryItem>(const Case&)> parameters;
};

// The closed form for the case's segregation and diffusion models, or nullptr.
const ClosedForm* find_closed_form(const Case& c);

// "force_based + shear_scaled", ...: the pairs that have one, for messages.
std::string closed_form_pairs();

}  // namespace segrheo
