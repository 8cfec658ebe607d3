// Diffusivity: the mean-square displacement in y of recorded grains and the constant b of the
// diffusion law D = b d^2 gammadot (docs/theory.md, "Parameters and what the calibration
// delivers"; Fan et al., PRL 115, 088001 (2015), b = 0.042 as the fallback).
//
//   MSD(tau_l) = < (y_k(t_f + tau_l) - y_k(t_f))^2 >  over grains k and every start frame f  (MSD1)
//   with tau_l = l dt_frame for lags l = 1..max_lag; frames must be equally spaced.
//   D = slope of MSD against tau / 2 (least squares through the lags from min_lag on, which
//   skips the ballistic start, MSD ~ tau^2, of the shortest lags) (MSD2) b = D / (d^2 gammadot)
//   (MSD3)
// In a sheared flow the grains must be sampled from a band where gammadot is about uniform, and
// for a time short enough that they stay in it (a few 1 / gammadot); the estimate is then the
// local b at that band's gammadot.
#pragma once

#include <cstddef>
#include <vector>

#include "segrheo/dem/measure/trajectory_recorder.hpp"

namespace segrheo::dem {

struct MeanSquareDisplacement {
  std::vector<double> lag_times;  // tau_l, l = 1..max_lag
  std::vector<double> msd;        // (MSD1)
};

// Throws std::invalid_argument unless 1 <= max_lag < frames and the frames are equally spaced (to
// 1e-9 of the spacing).
MeanSquareDisplacement mean_square_displacement(const TrajectoryRecorder& trajectories,
                                                std::size_t max_lag);

// (MSD2) from lag min_lag (1-based) to the largest; throws std::invalid_argument for fewer than
// two lags in the fit.
double diffusion_coefficient(const MeanSquareDisplacement& msd, std::size_t min_lag = 1);

// (MSD3); throws std::invalid_argument unless d > 0 and gammadot > 0.
double diffusivity_constant(double diffusion, double diameter, double shear_rate);

}  // namespace segrheo::dem
