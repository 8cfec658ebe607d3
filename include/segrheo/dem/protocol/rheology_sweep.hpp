// RheologySweep: the flows that give the mu(I) and phi(I) laws (docs/theory.md, "Parameters and
// what the calibration delivers"): one monodisperse layer run in turn at each incline of the list
// (steepest first, so every flow starts from a faster one and decelerates into its steady state
// rather than having to start from rest), each until the flow is steady (steady_flow.hpp, at least
// settle_time), then averaged over average_time into a depth profile. Each incline is one unit of
// work and of restart, like a cycle of the intruder protocol, and gives a CycleRecord (its profile;
// no trajectories).
// rheology_points() then takes the bulk bins of every incline, clear of the base (exclude_base)
// and of the surface (exclude_surface below the height where phi falls to half its bulk value),
// as (I, mu, phi) for fit_rheology (rheology_fit.hpp).
#pragma once

#include <span>
#include <vector>

#include "segrheo/dem/measure/steady_flow.hpp"
#include "segrheo/dem/protocol/calibration_analysis.hpp"
#include "segrheo/dem/protocol/intruder_protocol.hpp"
#include "segrheo/dem/protocol/rheology_fit.hpp"

namespace segrheo::dem {

struct RheologySweepSettings {
  std::vector<double> inclines_degrees{28.0, 26.0, 24.0, 22.0};
  double start_time = 10.0;   // the fall from the lattice at the first incline
  double settle_time = 50.0;  // minimum per incline
  double max_settle_time = 2000.0;
  double ke_window = 5.0, ke_sample_interval = 0.1, ke_tolerance = 0.02;
  double average_time = 50.0;
  double profile_interval = 0.5;
  double profile_bin_width = 1.0;
  double exclude_base = 2.0;     // d_S
  double exclude_surface = 3.0;  // d_S
};

class RheologySweep {
 public:
  // Throws std::invalid_argument for no inclines or times that are not whole numbers of steps.
  RheologySweep(Simulation& simulation, double base_top, const RheologySweepSettings& settings);
  // Incline k: settle, then average (CycleRecord::cycle = k, kinetic_energy, profile).
  CycleRecord run_incline(int k, const ProtocolMonitor& monitor = {});

 private:
  Simulation& simulation_;
  double base_top_;
  RheologySweepSettings settings_;
};

// The bulk bins of each incline's averaged profile (records[k] at inclines_degrees[k]) as points
// of fit_rheology; bins with I <= 1e-4 (a layer that stopped) are left out.
std::vector<RheologyPoint> rheology_points(std::span<const CycleRecord> records,
                                           const RheologySweepSettings& settings);

}  // namespace segrheo::dem
