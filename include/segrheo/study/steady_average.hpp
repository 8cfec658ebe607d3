// The steady profile of a DEM mixture run, shown steady rather than assumed: the centre-of-mass
// separation of the species s(t) = y_L - y_S of every window is fitted with an approach to a
// plateau,
//   s(t) = s_inf - (s_inf - s_0) exp(-(t - t_1) / T)                                     (SA1)
// (t_1 the first window's midpoint; the fit's covariance is scaled by the integrated
// autocorrelation time of its residuals, at least 1, since successive windows are not
// independent: SA5), the profile is averaged over the windows after the fit has
// made 98% of its approach, t >= t_1 + T ln 50, and its standard error is taken over blocks of
// consecutive windows (100 time units by default):
//   x_bin = mean over blocks of X_block,   se = sd over blocks / sqrt(blocks)            (SA2)
// with f_L and u of a block weighted by phi, f_L = sum(phi f_L) / sum(phi), as the volumes in
// the slab are. A bin enters only if at least half the blocks have grains in it. A mixture of
// three or more species has every species' share averaged the same way, and s is the separation
// of the largest and the smallest species; SA1 is fitted to the separation of every pair adjacent
// in size too (a middle pair may still sort after the outer ones have settled), and the run is
// steady when each whose fit determines its T has made 98% of its approach; the average starts at
// the latest of their 98% times.
// Successive blocks are not independent where the flow fluctuates more slowly than a block (in
// the project's runs the layer's structure does, on the scale of the segregation time), and SA2
// then understates the error. The squared errors of blocks m times as long (the longest with at
// least five of them, over the same windows), summed over the bins, against those of SA2,
//   g = sum_bins se_m^2 / sum_bins se^2,   se -> se sqrt(max(1, g))                     (SA4)
// for each of phi, f_L, u and every species' share: a lower bound of the correction where the
// errors still grow with the block length (docs/theory.md, SA4).
// Where the windows carry each species' mean-square displacement in a band about mid-height
// (mixture_run.hpp), the diffusivity constant of the mixture's own flow follows per window,
//   b_S = D_S / (d_S^2 gammadot),  b_L = D_L / (d_L^2 gammadot),
//   b_mix = (f D_L + (1 - f) D_S) / (d_mix^2 gammadot),  d_mix = 1 + (r - 1) f           (SA3)
// with gammadot the least-squares slope of u(y) and f the mean f_L over the window's bins in the
// band; means and standard errors over the steady windows. Three or more species: b_n = D_n /
// (d_n^2 gammadot) of each, b_mix = sum_n f_n D_n / (d_mix^2 gammadot), d_mix = sum_n f_n d_n,
// with f_n each species' mean share over the band's bins.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "segrheo/dem/protocol/intruder_protocol.hpp"
#include "segrheo/model/reference_profile.hpp"

namespace segrheo {

struct PlateauFit {
  double s_inf = 0.0, s_0 = 0.0, time_constant = 0.0;  // (SA1), d_S and sqrt(d_S/g)
  double s_inf_se = 0.0, time_constant_se = 0.0;       // with SA5's correction
  double residual_tau = 1.0;                           // SA5's tau of the residuals, in windows
  double t_first = 0.0, t_last = 0.0;                  // the series' first and last times
  double approach = 0.0;  // 1 - exp(-(t_last - t_first) / T): the share of the approach made
  double rms = 0.0;       // of the residuals
  bool converged = false;
  // converged with finite errors and every parameter determined by the series (a flat series,
  // or one still straight at its end, leaves T undetermined)
  bool determined = false;
};

// Throws std::invalid_argument for fewer than four points.
PlateauFit fit_plateau(std::span<const double> t, std::span<const double> s);

// Where a separation overshoots its end (a middle pair of three or more species rises with the
// fast sorting of the outer ones and falls back with the slow one), SA1 is fitted from the
// overshoot on: the last window where the running mean over five windows peaks (or dips) by more
// than 5% of its range beyond the mean of the last five, with ten windows after it at least;
// 0 (the whole series) otherwise, and for fewer than 20 windows.
std::size_t separation_turning_point(std::span<const double> s);

// tau = 1 + 2 sum_{k=1}^{M} rho_k of a series (Sokal's window: the smallest M >= 5 tau, M < n/4):
// the factor by which its correlations multiply the variance of a mean (SA5). 1 for fewer than
// eight points or a constant series.
double integrated_correlation_time(std::span<const double> x);

struct SteadyAverageOptions {
  double block_time = 100.0;            // SA2's blocks, sqrt(d_S/g)
  double approach_share = 0.98;         // the share of the fitted approach that counts as steady
  std::optional<double> steady_from;    // override: average windows starting at or after this
  double size_ratio = 0.0;              // r, for SA3 (0: no b)
  std::vector<double> diameters;        // three or more species: each d_n (d_S), smallest first
  double msd_band = 1.5;                // the band's half-width, d_S
  bool correct_for_correlation = true;  // SA4 (false: SA2's errors as they are)
  int min_long_blocks = 5;              // SA4's longest blocks: at least this many of them
};

// SA4's check: the long blocks and each quantity's g (1 where no check was possible).
struct BlockCorrelation {
  double long_block_time = 0.0;  // m times the block time, sqrt(d_S/g)
  int long_blocks = 0;
  double phi = 1.0, f_L = 1.0, u = 1.0;
  std::vector<double> species;  // every species' share, smallest first (three or more species)
  bool applied = false;         // the errors were multiplied by sqrt(max(1, g))
};

struct MeanAndError {
  double mean = 0.0, se = 0.0;
  int n = 0;
};

// SA3 over the steady windows.
struct MixtureDiffusivity {
  MeanAndError b_small, b_large, b_mix, shear_rate, height;
  std::vector<MeanAndError> b_species;  // three or more species: each one's b, smallest first
};

struct SteadyAverage {
  ReferenceProfile profile;  // y, phi, f_L, u with their _se, the centres against time
  PlateauFit plateau;
  // Three or more species: SA1 of each pair adjacent in size (the larger's centre minus the
  // smaller's), smallest pair first.
  std::vector<PlateauFit> pair_plateaus;
  double steady_from = 0.0;  // first averaged window's start
  int blocks = 0, windows = 0;
  bool shown_steady = false;  // the plateau fit reached approach_share within the run
  std::optional<MixtureDiffusivity> diffusivity;  // when the windows carry SA3's displacements
  std::optional<BlockCorrelation> correlation;    // SA4, when there were blocks enough for it
  std::vector<std::string> notes;
};

// `windows`: the run's records in order (CycleRecord::start_time, profile with large_fraction),
// each `window_time` long. Throws std::invalid_argument when fewer than two blocks are left to
// average.
SteadyAverage steady_average(std::span<const dem::CycleRecord> windows, double window_time,
                             const SteadyAverageOptions& options = {});

}  // namespace segrheo
