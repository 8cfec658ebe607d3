// Steady flow: the test the paper uses for "the flow is steady" (Tripathi et al. 2021: "a constant
// average kinetic energy of the flowing layer"), shared by the intruder protocol's hold and the
// rheology sweep: the kinetic energy per mobile grain is sampled every sample_interval, averaged
// over windows of `window`, and the flow is steady once two successive window means differ by less
// than `tolerance` of their mean, after at least min_time.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "segrheo/dem/engine/simulation.hpp"

namespace segrheo::dem {

// What a long run is doing, for progress reports: phase ("start-up", "hold", "track", "settle",
// "average"), the cycle (or incline index), and the simulation time.
using ProtocolMonitor = std::function<void(const std::string& phase, int cycle, double time)>;
inline constexpr std::int64_t kMonitorEvery = 1000;  // steps between calls of a monitor

struct SteadyFlowSettings {
  double min_time = 0.0;
  double max_time = 2000.0;
  double window = 5.0;
  double sample_interval = 0.1;
  double tolerance = 0.02;
};

struct SteadyFlowResult {
  double duration = 0.0;        // time run
  double kinetic_energy = 0.0;  // mean of the last window, per mobile grain (m_S g d_S)
};

// Mean kinetic energy per mobile grain, translational and rotational (m_S g d_S).
double kinetic_energy_per_grain(const Simulation& simulation);

// The number of steps of `duration`; std::invalid_argument unless it is a whole number of steps.
std::int64_t whole_steps(const Simulation& simulation, double duration);

// Runs `steps` steps, calling `monitor` every kMonitorEvery steps of the simulation's step count.
// The steps go to Simulation::run in runs between the monitor's calls (one parallel region per
// run when threaded, not one per step).
void run_monitored(Simulation& simulation, std::int64_t steps, const ProtocolMonitor& monitor,
                   const std::string& phase, int cycle);

// run_monitored for `duration`.
void advance(Simulation& simulation, double duration, const ProtocolMonitor& monitor,
             const std::string& phase, int cycle);

// Runs until steady (above); SolverError (errors.hpp) naming `what` after max_time.
SteadyFlowResult run_until_steady(Simulation& simulation, const SteadyFlowSettings& settings,
                                  const ProtocolMonitor& monitor, const std::string& phase,
                                  int cycle, const std::string& what);

}  // namespace segrheo::dem
