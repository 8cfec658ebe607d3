// Several independent runs of one scene (other seeds, another engine) combined into one reference
// profile whose error bars carry the scatter between runs, not only each run's time average.
//
// A run's block standard errors (study/steady_average.hpp, SA2) measure how well its time average
// is known; two runs of one scene can still differ by more (slow modes of the steady flow, longer
// than the blocks; docs/validation.md "The run-to-run scatter"). Per bin all n runs have, with x_i
// the steady mean of run i and e_i its block standard error,
//   m = (1/n) sum x_i,   v = sum (x_i - m)^2 / (n - 1),   w = (1/n) sum e_i^2              (RE1)
// v estimates the variance of one run's profile about the scene's, w what the block errors alone
// say it is. Their ratio pooled over the bins,
//   kappa^2 = max(1, sum v / sum w)                                                        (RE2)
// is the factor by which the block variances understate the run-to-run variance. With it,
//   se_m = sqrt(kappa^2 w / n)   (the combined profile's standard error)
//   sd   = sqrt(kappa^2 w)       (the scatter of one run about the scene's profile)        (RE3)
// The pooled form assumes that scatter is proportional to the block error from bin to bin; a
// per-bin v alone has n - 1 degrees of freedom, too few to use with two or three runs. kappa^2
// has about (n - 1) x bins degrees of freedom, fewer where neighbouring bins move together. When a
// run gives no standard errors, v alone is used per bin (se_m = sqrt(v / n)), and said so.
// kappa^2 is floored at 1: runs that agree better than their block errors keep those errors.
// Runs of three or more species have each species' share combined the same way.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "segrheo/model/reference_profile.hpp"

namespace segrheo {

// RE2 for one quantity.
struct RunScatter {
  double kappa2 = 1.0;  // after the floor
  double ratio = 0.0;   // sum v / sum w before the floor (0 when unpooled)
  bool pooled = false;  // false: no block errors, v per bin
  int bins = 0;
};

struct RunEnsemble {
  // Mean profile over the bins every run has, with se_m as *_se; runs = n and the scatter factors
  // kappa (ReferenceProfile::*_scatter) set; the centres of mass against time averaged when every
  // run has them at the same times.
  ReferenceProfile profile;
  RunScatter f_L, u, phi;
  std::vector<std::string> notes;
};

// Throws std::invalid_argument for fewer than two runs; ConfigError (naming the run) for a run of
// another scene (size ratio, f_T, density ratio, incline) than the first, or when the runs share no
// bin.
RunEnsemble combine_runs(std::span<const ReferenceProfile> runs);

}  // namespace segrheo
