#include "segrheo/dem/measure/steady_flow.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segrheo/errors.hpp"

namespace segrheo::dem {

double kinetic_energy_per_grain(const Simulation& simulation) {
  const ParticleStore& p = simulation.particles();
  const auto v = p.velocity();
  const auto w = p.angular_velocity();
  const auto m = p.mass();
  const auto inertia = p.inertia();
  const auto frozen = p.frozen();
  double sum = 0.0;
  std::size_t mobile = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (frozen[i] != 0) continue;
    sum += 0.5 * (m[i] * norm2(v[i]) + inertia[i] * norm2(w[i]));
    ++mobile;
  }
  return mobile > 0 ? sum / static_cast<double>(mobile) : 0.0;
}

std::int64_t whole_steps(const Simulation& simulation, double duration) {
  const double dt = simulation.settings().dt;
  const double steps = duration / dt;
  const double whole = std::round(steps);
  if (!std::isfinite(steps) || std::abs(steps - whole) > 1e-6 * std::max(1.0, whole)) {
    throw std::invalid_argument("time " + std::to_string(duration) +
                                " is not a whole number of steps dt = " + std::to_string(dt));
  }
  return static_cast<std::int64_t>(whole);
}

void run_monitored(Simulation& simulation, std::int64_t steps, const ProtocolMonitor& monitor,
                   const std::string& phase, int cycle) {
  const std::int64_t end = simulation.step_count() + steps;
  while (simulation.step_count() < end) {
    const std::int64_t now = simulation.step_count();
    const std::int64_t next_call = (now / kMonitorEvery + 1) * kMonitorEvery;
    simulation.run(std::min(end, next_call) - now);
    if (monitor && simulation.step_count() % kMonitorEvery == 0) {
      monitor(phase, cycle, simulation.time());
    }
  }
}

void advance(Simulation& simulation, double duration, const ProtocolMonitor& monitor,
             const std::string& phase, int cycle) {
  run_monitored(simulation, whole_steps(simulation, duration), monitor, phase, cycle);
}

SteadyFlowResult run_until_steady(Simulation& simulation, const SteadyFlowSettings& s,
                                  const ProtocolMonitor& monitor, const std::string& phase,
                                  int cycle, const std::string& what) {
  const double start = simulation.time();
  const auto samples = std::max(1L, std::lround(s.window / s.sample_interval));
  double previous = std::nan("");
  SteadyFlowResult result;
  for (;;) {
    double sum = 0.0;
    for (long k = 0; k < samples; ++k) {
      advance(simulation, s.sample_interval, monitor, phase, cycle);
      sum += kinetic_energy_per_grain(simulation);
    }
    const double mean = sum / static_cast<double>(samples);
    const double held = simulation.time() - start;
    const bool steady = std::isfinite(previous) &&
                        std::abs(mean - previous) <= s.tolerance * 0.5 * (mean + previous);
    result.kinetic_energy = mean;
    result.duration = held;
    if (held >= s.min_time - 1e-9 && steady) return result;
    if (held > s.max_time) {
      throw SolverError(what + ": the flow is not steady after " + std::to_string(held) +
                        " time units (kinetic energy per grain " + std::to_string(mean) +
                        " after " + std::to_string(previous) + ")");
    }
    previous = mean;
  }
}

}  // namespace segrheo::dem
