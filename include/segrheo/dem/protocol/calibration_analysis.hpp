// CalibrationAnalysis: from the CycleRecords of an intruder protocol run (intruder_protocol.hpp)
// to the continuum model's inputs (docs/theory.md, "Parameters and what the calibration delivers"):
//   - the depth profile averaged over the cycles' tracks: phi, u, and the stresses, each a plain
//     mean over cycles of the cycle means (every cycle samples the same number of snapshots);
//     gammadot by central differences of the mean u (DP3), P = sigma_yy, tau = -sigma_xy,
//     mu = tau / P, eta = tau / gammadot, I = gammadot d_S / sqrt(P / rho_p) (DP5);
//   - per mass, v_L (rise_velocity.hpp) and x = eta d_L v_L with eta interpolated (linearly in y)
//     at the mean height of that mass's trajectories ("eta at the intruder's depth" [paper]),
//     sigma_x = eta d_L se(v_L) (eta's own error, a few percent, is not carried; when a mass has
//     a single trajectory, and so no error, the fit is unweighted);
//   - m_N and c with 95% intervals (neutral_mass_fit.hpp);
//   - phi, gammadot, I and eta at the tether height, where the intruders were measured;
//   - b = D / (d_S^2 gammadot) per cycle from the small grains' mean-square displacement (MSD3),
//     with gammadot of the mean profile at the tether height; its mean and standard error.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "segrheo/dem/protocol/intruder_protocol.hpp"
#include "segrheo/dem/protocol/neutral_mass_fit.hpp"
#include "segrheo/dem/protocol/rise_velocity.hpp"

namespace segrheo::dem {

struct FlowProfile {
  std::vector<double> y;  // bin centres, d_S above the top of the base
  std::vector<double> phi, u, shear_rate, pressure, shear_stress, friction, viscosity,
      inertial_number;
};

struct Calibration {
  int cycles = 0;
  std::size_t trajectories = 0;
  FlowProfile profile;
  std::vector<RiseVelocity> velocities;
  std::vector<NeutralMassPoint> points;
  NeutralMassFit fit;
  double tether_height = 0.0;  // where the following were taken, d_S above the base
  double phi = 0.0, shear_rate = 0.0, inertial_number = 0.0, viscosity = 0.0, friction = 0.0;
  double b = 0.0, b_standard_error = 0.0;  // 0 when no cycle measured a diffusivity
  // The kinetic energy per grain at each release, and its relative change from the first cycle
  // to the last: a flow that was still speeding up or slowing down was not steady, whatever the
  // hold's local test said (0 when not measured, e.g. from LAMMPS).
  std::vector<double> kinetic_energy;
  double kinetic_energy_drift = 0.0;
};

// Averages `cycles` bin by bin over the bins all of them have (the surface moves a little).
// Throws std::invalid_argument for no cycles.
FlowProfile average_profiles(std::span<const CycleRecord> cycles);

// Linear interpolation of `column` of `profile` at height y (clamped to the end bins).
double profile_at(const FlowProfile& profile, const std::vector<double>& column, double y);

// Throws std::invalid_argument for no cycles or fewer than two masses (fit_neutral_mass).
Calibration analyse_calibration(std::span<const CycleRecord> cycles, double incline_radians,
                                double tether_height);

}  // namespace segrheo::dem
