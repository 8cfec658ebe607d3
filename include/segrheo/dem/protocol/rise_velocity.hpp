// RiseVelocity: the mean rise velocity v_L of released intruders of one mass, as the paper takes
// it: the least-squares slope of the mean trajectory <y(t) - y(0)> (Tripathi et al. 2021, Fig.
// 1(c)). A least-squares slope is linear in the data, so on a common time grid the slope of the
// mean trajectory is the mean of the trajectories' own slopes; their spread gives the standard
// error, sd(slopes) / sqrt(n), which is what the fit of neutral_mass_fit.hpp weighs by.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "segrheo/dem/protocol/intruder_protocol.hpp"

namespace segrheo::dem {

struct RiseVelocity {
  double mass = 0.0;      // m_L, m_S
  double diameter = 0.0;  // d_L, d_S
  std::size_t trajectories = 0;
  double velocity = 0.0;        // v_L, sqrt(g d_S) (positive upwards)
  double standard_error = 0.0;  // of v_L; 0 with a single trajectory
  double mean_height = 0.0;     // mean of y over all frames and trajectories, d_S above the base
};

// v_L of trajectories that share one mass, diameter and time grid (to 1e-9; std::invalid_argument
// otherwise, or for none, or fewer than two frames).
RiseVelocity rise_velocity(std::span<const IntruderTrajectory> trajectories);

// One RiseVelocity per distinct mass, in increasing mass.
std::vector<RiseVelocity> rise_velocities(std::span<const IntruderTrajectory> trajectories);

}  // namespace segrheo::dem
