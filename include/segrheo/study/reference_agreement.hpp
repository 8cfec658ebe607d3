// Two reference profiles of one scene compared with each other: two DEM runs of the same mixture
// (another box size, another engine such as LAMMPS, another seed), or a DEM run and an experiment
// reduced to the same bins. Where both have a bin at the same height, the difference d = b - a
// has the combined standard error s = sqrt(se_a^2 + se_b^2) (independent runs), and
//   rms = sqrt(mean d^2),  max_abs = max |d|,  chi2_per_point = mean (d / s)^2,
//   within_95 = the share of bins with |d| <= 1.96 s                                      (RA1)
// for f_L, u and phi where both give them with errors. Two runs that agree within their error
// bars have chi2_per_point near 1 and within_95 near 0.95 (tested by replicates). The bins used
// are those both have, between 0 and the lower of the two surfaces (by default), so that the
// comparison does not run into a dilated run's empty top bins.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "segrheo/model/reference_profile.hpp"
#include "segrheo/study/profile_comparison.hpp"

namespace segrheo {

struct AgreementStats {
  double rms = 0.0, max_abs = 0.0;
  std::optional<double> chi2_per_point, within_95;  // where both give standard errors
  int points = 0;
};

struct AgreementBin {
  double y = 0.0;
  double f_a = 0.0, f_a_se = 0.0, f_b = 0.0, f_b_se = 0.0;  // se NaN when not given
  double u_a = 0.0, u_a_se = 0.0, u_b = 0.0, u_b_se = 0.0;  // NaN when not given
  double phi_a = 0.0, phi_a_se = 0.0, phi_b = 0.0, phi_b_se = 0.0;
};

struct ReferenceAgreement {
  std::vector<AgreementBin> bins;
  double y_min = 0.0, y_max = 0.0;
  int unmatched = 0;  // bins of either reference without a partner at the same height
  int skipped = 0;    // matched bins outside [y_min, y_max]
  AgreementStats f_L, f_L_above_base;
  std::optional<AgreementStats> u, phi;
  // Three or more species: each species both name, on its share (RA1 with the block errors).
  std::vector<std::pair<std::string, AgreementStats>> species;
  std::vector<std::string> notes;
};

// When one side is a single run and the other an ensemble of runs (study/run_ensemble.hpp), the
// single run's error is its block error times the ensemble's kappa (or the ensemble's per-bin
// scatter of one run, RE3): under agreement it is one more run of the scene, so
// s = sqrt(sd_run^2 + se_m^2).
//
// Throws ConfigError naming both sources when they are runs of different scenes (size ratio,
// f_T, incline), when they share no bin, or when the range holds none.
ReferenceAgreement compare_references(const ReferenceProfile& a, const ReferenceProfile& b,
                                      const ComparisonOptions& options = {});

// Throws ConfigError naming b when a and b are runs of different scenes (size ratio, f_T, density
// ratio, incline).
void check_same_scene(const ReferenceProfile& a, const ReferenceProfile& b);

// agreement.yaml (the statistics, the sources and their averaging), agreement.csv (per bin) and,
// when gnuplot is there and `plot`, f_L.png and u.png of both with their 95% error bars; written
// whole or not at all. `context` lines go into agreement.yaml (steadiness of each run). Returns
// notices (e.g. no gnuplot).
std::vector<std::string> write_agreement(
    const std::string& directory, const ReferenceAgreement& agreement, const ReferenceProfile& a,
    const ReferenceProfile& b, const std::vector<std::pair<std::string, std::string>>& context,
    bool plot);

}  // namespace segrheo
