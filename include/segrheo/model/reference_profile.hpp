// Reference data a prediction is judged against: depth profiles from DEM of the mixture or from
// experiments, with standard errors where the source gives them, and optionally the species'
// centres of mass against time. Plain data; io/reference_reader reads it from a CSV file, and
// study/steady_average makes it from the windows of a DEM mixture run. Units: d_S, sqrt(d_S/g),
// sqrt(g d_S); y is measured from the base.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace segrheo {

struct ReferenceProfile {
  std::string source;  // file or run directory, for messages
  std::vector<double> y, f_L;
  std::vector<double> f_L_se, u, u_se, phi, phi_se;  // each empty or of the size of y
  std::vector<int> lines;  // line of each row in the source file (0 when derived)

  // A DEM mixture run's conditions, to check that a case describes the same scene.
  std::optional<double> size_ratio, large_fraction, inclination_deg, density_ratio;
  std::optional<std::size_t> species_count;  // 2 for a binary run
  // The surface: where phi falls to half its bulk value (only when phi is given).
  std::optional<double> surface_height;
  std::string averaging;  // how the profile was averaged (a DEM run), for reports

  // A mixture of three or more species: every species' share per bin (a DEM run's smallest
  // first, a CSV file's in its columns' order; f_L is the largest's), with standard errors (each
  // empty where the source gave none), and the species' names.
  std::vector<std::string> species_names;
  std::vector<std::vector<double>> species_f, species_f_se;

  // The species' centres of mass above the base against time (a DEM run from its start); with
  // three or more species each species' too (smallest first, as species_names).
  std::vector<double> t, centre_large, centre_small;
  std::vector<std::vector<double>> species_centre;

  // An ensemble of independent runs of the scene (study/run_ensemble.hpp): how many runs, per
  // quantity the factor kappa by which one run's block standard errors understate its scatter
  // about the scene's profile (RE2; 1 for a single run, 0 when the runs gave no block errors),
  // and per bin that scatter (RE3; empty for a single run). The *_se of an ensemble are those of
  // its mean.
  int runs = 1;
  double f_L_scatter = 1.0, u_scatter = 1.0, phi_scatter = 1.0;
  std::vector<double> f_L_run_sd, u_run_sd, phi_run_sd;

  [[nodiscard]] std::size_t size() const { return y.size(); }
  [[nodiscard]] bool has_u() const { return !u.empty(); }
};

// Where phi falls to half its mean over the bins between 20% and 60% of the highest bin with
// phi > 0 (linear interpolation between bins); nullopt without phi or without such a fall.
std::optional<double> half_bulk_height(const std::vector<double>& y,
                                       const std::vector<double>& phi);

}  // namespace segrheo
