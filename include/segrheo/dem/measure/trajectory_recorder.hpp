// TrajectoryRecorder: y(t) of chosen grains (intruders, or a sample of small grains for the
// diffusivity), one row per call to record(), for the intruder protocol (docs/theory.md, "DEM scene
// and protocol": y(t) tracked for 50 time units after release) and the mean-square displacement of
// diffusivity.hpp. y is the open axis of the chute, so it needs no unwrapping.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {

class TrajectoryRecorder {
 public:
  // Throws std::invalid_argument for an empty id list.
  explicit TrajectoryRecorder(std::vector<std::size_t> ids);

  // Appends y of every tracked grain at the simulation's time (std::out_of_range for an id that is
  // not a grain of the simulation).
  void record(const Simulation& simulation);
  // Appends one row given directly (synthetic trajectories, dump files of another engine); throws
  // std::invalid_argument unless y has one entry per tracked grain and t does not go backwards.
  void record(double t, std::span<const double> y);

  [[nodiscard]] std::span<const std::size_t> ids() const { return ids_; }
  [[nodiscard]] std::size_t grains() const { return ids_.size(); }
  [[nodiscard]] std::size_t frames() const { return times_.size(); }
  [[nodiscard]] std::span<const double> times() const { return times_; }
  // y of tracked grain k (index into ids()) in frame f.
  [[nodiscard]] double y(std::size_t frame, std::size_t k) const;
  // The mean over the tracked grains of y(t) - y(t_0) in each frame (the paper's mean trajectory).
  [[nodiscard]] std::vector<double> mean_displacement() const;
  // Least-squares slope of mean_displacement() against t: the mean rise velocity v_L (paper:
  // "v_L = slope of the mean trajectory"). Throws std::logic_error with fewer than two frames.
  [[nodiscard]] double mean_velocity() const;

 private:
  std::vector<std::size_t> ids_;
  std::vector<double> times_, y_;  // y_ row-major: frame f, grain k at f * grains() + k
};

}  // namespace segrheo::dem
