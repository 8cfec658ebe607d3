// A prediction measured against reference data, bin by bin: the prediction is interpolated
// linearly to each reference bin's height, and the differences d = prediction - reference give
//   rms = sqrt(mean d^2),  max_abs = max |d|,  chi2_per_point = mean (d / se)^2            (PC1)
// over the bins in [y_min, y_max] (by default every reference bin inside the layer, 0 <= y <= h).
// The rms is given also without the bins below `base_layer` (1 d_S): DEM layers the grains against
// a bumpy base, which a continuum does not describe (docs/validation.md). When both give the
// species' centres of mass against time, their separation s = y_L - y_S is compared the same way
// at the reference's times within the prediction's, and the approach to the plateau (SA1 of
// steady_average.hpp) is fitted to each of the two separations over those times: the ratio of
// their time constants says how much faster or slower the prediction segregates, apart from
// where it ends. With three or more species, each species that both sides name is compared on
// its share f_n(y) too, and in time each pair adjacent in size on its own separation (the
// largest and the smallest species' can settle while a middle pair still sorts).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "segrheo/model/profile.hpp"
#include "segrheo/model/reference_profile.hpp"
#include "segrheo/study/steady_average.hpp"

namespace segrheo {

// What a prediction offers for comparison: the profile on [0, h] and, for a transient, the
// centres of mass of the species against time.
struct Prediction {
  std::vector<double> y, f_L, u, phi;  // u, phi may be empty
  double height = 0.0;                 // h
  std::vector<double> t, separation;
  // Three or more species: each species' centre of mass on t, by name.
  std::vector<SpeciesColumn> centres;
  // Optional band (study/uncertainty_band): lower and upper f_L and u on y.
  std::vector<double> f_L_low, f_L_high, u_low, u_high;
  // Three or more species: each species' volume fraction on y, by name.
  std::vector<SpeciesColumn> species;
};

Prediction prediction_of(const SolverResult& result, double height);

// The separation s(t) = y_large(t) - y_small(t) from two columns of a time series (a mixture of
// three or more species: the largest's and the smallest's centres of mass); nothing when either
// column is missing.
void separation_from_series(Prediction& prediction, const TimeSeries& series,
                            const std::string& large_column, const std::string& small_column);

// Each named species' centre of mass from the series' column y_cm_<name> (three or more
// species), on the prediction's t; a species without its column is left out.
void centres_from_series(Prediction& prediction, const TimeSeries& series,
                         const std::vector<std::string>& names);

struct ComparisonOptions {
  std::optional<double> y_min, y_max;
  double base_layer = 1.0;  // d_S; the rms is given also for y >= base_layer
};

struct ComparedBin {
  double y = 0.0;
  int line = 0;                                  // in the reference file (0: derived)
  double f_ref = 0.0, f_se = 0.0, f_pred = 0.0;  // f_se NaN when not given
  double u_ref = 0.0, u_se = 0.0, u_pred = 0.0;  // NaN when not given
  double phi_ref = 0.0, phi_pred = 0.0;          // NaN when not given
  // Within the prediction's band widened by the reference's own 95% interval (1.96 se).
  bool f_in_band = false, u_in_band = false;
};

struct SeriesStats {
  double rms = 0.0, max_abs = 0.0;
  std::optional<double> chi2_per_point;
};

// Three or more species: the separation of two species adjacent in size (the upper's centre
// minus the lower's, d_S) at the times of ProfileComparison::t, with SA1 fitted to each side.
// A reference that overshoots (separation_turning_point) has its SA1 fitted from the overshoot
// on, and the two time constants are then of different stages: no ratio of them is claimed.
struct ComparedSeparation {
  std::string lower, upper;
  std::vector<double> s_ref, s_pred;
  double rms = 0.0;
  std::optional<PlateauFit> fit_ref, fit_pred;
  bool overshoots = false;
  [[nodiscard]] bool time_constants_comparable() const {
    return !overshoots && fit_ref && fit_pred && fit_ref->determined && fit_pred->determined;
  }
};

// One species' share in every bin of ProfileComparison::bins, in their order.
struct ComparedSpecies {
  std::string name;
  SeriesStats stats;
  std::vector<double> reference, se, prediction;  // se NaN when not given
  [[nodiscard]] double difference(std::size_t bin) const {
    return prediction[bin] - reference[bin];
  }
};

struct ProfileComparison {
  std::vector<ComparedBin> bins;
  double height = 0.0, y_min = 0.0, y_max = 0.0;
  int skipped = 0;  // reference bins outside [y_min, y_max]
  SeriesStats f_L, f_L_above_base;
  std::optional<SeriesStats> u, phi;
  std::optional<double> f_in_band_share, u_in_band_share;
  // Transient: the separation at the reference's times.
  std::vector<double> t, s_ref, s_pred;
  std::optional<double> separation_rms;
  // SA1 fitted to the reference's and to the prediction's separation over the times above (at
  // least four of them).
  std::optional<PlateauFit> separation_fit_ref, separation_fit_pred;
  // Three or more species: each pair adjacent in size that both sides have, smallest first.
  std::vector<ComparedSeparation> pair_separations;
  // Three or more species: each species both name, over the same bins (PC1 on its share), and
  // the names only one side has.
  std::vector<ComparedSpecies> species;
  std::vector<std::string> unmatched_species;
};

// Throws ConfigError naming the reference for an empty range or a range beyond the layer.
ProfileComparison compare_profiles(const Prediction& prediction, const ReferenceProfile& reference,
                                   const ComparisonOptions& options = {});

// Linear interpolation of (x, v) at q, constant beyond the ends; x increasing.
double interpolate(const std::vector<double>& x, const std::vector<double>& v, double q);

}  // namespace segrheo
