#include "segrheo/dem/measure/diffusivity.hpp"

#include <cmath>
#include <span>
#include <stdexcept>

#include "segrheo/dem/measure/least_squares_slope.hpp"

namespace segrheo::dem {

MeanSquareDisplacement mean_square_displacement(const TrajectoryRecorder& trajectories,
                                                std::size_t max_lag) {
  const std::size_t frames = trajectories.frames();
  if (max_lag < 1 || max_lag >= frames) {
    throw std::invalid_argument("mean_square_displacement: need 1 <= max_lag < frames");
  }
  const auto t = trajectories.times();
  const double spacing = t[1] - t[0];
  for (std::size_t f = 1; f < frames; ++f) {
    if (!(spacing > 0.0) || std::fabs(t[f] - t[f - 1] - spacing) > 1e-9 * spacing) {
      throw std::invalid_argument("mean_square_displacement: frames must be equally spaced");
    }
  }
  MeanSquareDisplacement result;
  for (std::size_t lag = 1; lag <= max_lag; ++lag) {
    double sum = 0.0;
    for (std::size_t f = 0; f + lag < frames; ++f) {
      for (std::size_t k = 0; k < trajectories.grains(); ++k) {
        const double dy = trajectories.y(f + lag, k) - trajectories.y(f, k);
        sum += dy * dy;
      }
    }
    const auto samples = static_cast<double>((frames - lag) * trajectories.grains());
    result.lag_times.push_back(static_cast<double>(lag) * spacing);
    result.msd.push_back(sum / samples);
  }
  return result;
}

double diffusion_coefficient(const MeanSquareDisplacement& msd, std::size_t min_lag) {
  if (min_lag < 1 || min_lag + 1 > msd.msd.size()) {
    throw std::invalid_argument("diffusion_coefficient: need two lags from min_lag on");
  }
  const std::size_t first = min_lag - 1;
  return 0.5 * least_squares_slope(std::span(msd.lag_times).subspan(first),
                                   std::span(msd.msd).subspan(first));
}

double diffusivity_constant(double diffusion, double diameter, double shear_rate) {
  if (!(diameter > 0.0) || !(shear_rate > 0.0)) {
    throw std::invalid_argument("diffusivity_constant: need d > 0 and gammadot > 0");
  }
  return diffusion / (diameter * diameter * shear_rate);
}

}  // namespace segrheo::dem
