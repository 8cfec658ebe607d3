#include "segrheo/dem/protocol/rise_velocity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segrheo/dem/measure/least_squares_slope.hpp"

namespace segrheo::dem {

RiseVelocity rise_velocity(std::span<const IntruderTrajectory> trajectories) {
  if (trajectories.empty()) throw std::invalid_argument("rise_velocity: no trajectories");
  const IntruderTrajectory& first = trajectories.front();
  if (first.t.size() < 2) throw std::invalid_argument("rise_velocity: fewer than two frames");
  RiseVelocity out;
  out.mass = first.mass;
  out.diameter = first.diameter;
  out.trajectories = trajectories.size();
  std::vector<double> slopes;
  double height_sum = 0.0;
  std::size_t height_count = 0;
  for (const IntruderTrajectory& tr : trajectories) {
    bool same_grid = tr.t.size() == first.t.size();
    for (std::size_t f = 0; same_grid && f < tr.t.size(); ++f) {
      same_grid = std::abs(tr.t[f] - first.t[f]) <= 1e-9 * std::max(1.0, std::abs(first.t[f]));
    }
    if (tr.mass != first.mass || tr.diameter != first.diameter || !same_grid ||
        tr.y.size() != tr.t.size()) {
      throw std::invalid_argument(
          "rise_velocity: trajectories differ in mass, diameter or time grid");
    }
    slopes.push_back(least_squares_slope(tr.t, tr.y));
    for (const double y : tr.y) height_sum += y;
    height_count += tr.y.size();
  }
  const auto n = static_cast<double>(slopes.size());
  double mean = 0.0;
  for (const double s : slopes) mean += s;
  mean /= n;
  double var = 0.0;
  for (const double s : slopes) var += (s - mean) * (s - mean);
  out.velocity = mean;
  out.standard_error = slopes.size() > 1 ? std::sqrt(var / (n - 1.0) / n) : 0.0;
  out.mean_height = height_sum / static_cast<double>(height_count);
  return out;
}

std::vector<RiseVelocity> rise_velocities(std::span<const IntruderTrajectory> trajectories) {
  std::vector<double> masses;
  for (const auto& tr : trajectories) masses.push_back(tr.mass);
  std::sort(masses.begin(), masses.end());
  masses.erase(std::unique(masses.begin(), masses.end()), masses.end());
  std::vector<RiseVelocity> out;
  for (const double m : masses) {
    std::vector<IntruderTrajectory> same;
    for (const auto& tr : trajectories) {
      if (tr.mass == m) same.push_back(tr);
    }
    out.push_back(rise_velocity(same));
  }
  return out;
}

}  // namespace segrheo::dem
