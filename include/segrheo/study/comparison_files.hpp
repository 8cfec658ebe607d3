// Text forms of a comparison with reference data (`segrheo compare`) and of a fit (`segrheo
// fit`): comparison.yaml / fit.yaml (numbers with their units), comparison.csv (per reference
// bin), prediction.csv (the predicted profile and its band), separation.csv (transient), and the
// gnuplot script of the overlays (f_L.png, u.png, separation.png; f_species.png of every species
// of a mixture of three or more). Units: y in d_S, u in sqrt(g d_S), t in sqrt(d_S/g), f_L,
// f_<name> and phi dimensionless.
#pragma once

#include <string>
#include <vector>

#include "segrheo/model/reference_profile.hpp"
#include "segrheo/study/profile_comparison.hpp"
#include "segrheo/study/profile_fit.hpp"

namespace segrheo {

// What the files say about where the numbers came from.
struct ComparisonContext {
  std::string case_source, reference_source;
  std::string height_from;  // "case" or "reference"
  std::vector<std::string> notes;
  std::vector<std::pair<std::string, std::string>> extra;  // more key: value lines (steadiness)
};

std::string comparison_yaml(const ProfileComparison& c, const ReferenceProfile& ref,
                            const ComparisonContext& context);
std::string comparison_csv(const ProfileComparison& c);
std::string prediction_csv(const Prediction& p);
std::string separation_csv(const ProfileComparison& c);
// The overlays, reading comparison.csv, prediction.csv (and separation.csv when `transient`).
std::string comparison_plot_script(const std::string& title, const ProfileComparison& c,
                                   const Prediction& p, bool transient);

std::string fit_yaml(const ProfileFit& fit, const ComparisonContext& context);

}  // namespace segrheo
