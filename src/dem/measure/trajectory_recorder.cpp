#include "segrheo/dem/measure/trajectory_recorder.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "segrheo/dem/measure/least_squares_slope.hpp"

namespace segrheo::dem {

TrajectoryRecorder::TrajectoryRecorder(std::vector<std::size_t> ids) : ids_(std::move(ids)) {
  if (ids_.empty()) throw std::invalid_argument("TrajectoryRecorder: no grains to track");
}

void TrajectoryRecorder::record(const Simulation& simulation) {
  const ParticleStore& p = simulation.particles();
  const auto position = p.position();
  for (const std::size_t id : ids_) {
    if (id >= position.size()) {
      throw std::out_of_range("TrajectoryRecorder: no grain " + std::to_string(id));
    }
  }
  if (!times_.empty() && simulation.time() < times_.back()) {
    throw std::invalid_argument("TrajectoryRecorder: time went backwards");
  }
  times_.push_back(simulation.time());
  for (const std::size_t id : ids_) y_.push_back(position[p.index_of(id)].y);
}

void TrajectoryRecorder::record(double t, std::span<const double> y) {
  if (y.size() != ids_.size() || !std::isfinite(t) || (!times_.empty() && t < times_.back())) {
    throw std::invalid_argument("TrajectoryRecorder: one y per grain, t finite and not decreasing");
  }
  times_.push_back(t);
  y_.insert(y_.end(), y.begin(), y.end());
}

double TrajectoryRecorder::y(std::size_t frame, std::size_t k) const {
  if (frame >= frames() || k >= grains()) throw std::out_of_range("TrajectoryRecorder::y");
  return y_[frame * grains() + k];
}

std::vector<double> TrajectoryRecorder::mean_displacement() const {
  std::vector<double> mean(frames(), 0.0);
  for (std::size_t f = 0; f < frames(); ++f) {
    for (std::size_t k = 0; k < grains(); ++k) mean[f] += y_[f * grains() + k] - y_[k];
    mean[f] /= static_cast<double>(grains());
  }
  return mean;
}

double TrajectoryRecorder::mean_velocity() const {
  if (frames() < 2) throw std::logic_error("TrajectoryRecorder: need two frames for a slope");
  return least_squares_slope(times_, mean_displacement());
}

}  // namespace segrheo::dem
