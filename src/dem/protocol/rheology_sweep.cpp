#include "segrheo/dem/protocol/rheology_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "segrheo/dem/measure/depth_profiles.hpp"

namespace segrheo::dem {

RheologySweep::RheologySweep(Simulation& simulation, double base_top,
                             const RheologySweepSettings& settings)
    : simulation_(simulation), base_top_(base_top), settings_(settings) {
  if (settings_.inclines_degrees.empty()) {
    throw std::invalid_argument("RheologySweep: no inclines");
  }
  for (const double t : {settings_.start_time, settings_.ke_sample_interval, settings_.average_time,
                         settings_.profile_interval}) {
    (void)whole_steps(simulation_, t);
  }
  if (!(settings_.profile_bin_width > 0.0) || !(settings_.average_time > 0.0)) {
    throw std::invalid_argument("RheologySweep: bin width and average time must be > 0");
  }
}

CycleRecord RheologySweep::run_incline(int k, const ProtocolMonitor& monitor) {
  const auto& s = settings_;
  const double degrees = s.inclines_degrees.at(static_cast<std::size_t>(k));
  simulation_.set_incline(degrees * std::numbers::pi / 180.0);
  if (k == 0) advance(simulation_, s.start_time, monitor, "start-up", k);
  SteadyFlowSettings steady{s.settle_time, s.max_settle_time, s.ke_window, s.ke_sample_interval,
                            s.ke_tolerance};
  const SteadyFlowResult settled =
      run_until_steady(simulation_, steady, monitor, "settle", k,
                       "RheologySweep at " + std::to_string(degrees) + " degrees");
  CycleRecord record;
  record.cycle = k;
  record.hold_duration = settled.duration;
  record.kinetic_energy = settled.kinetic_energy;
  record.start_time = simulation_.time();

  const ParticleStore& p = simulation_.particles();
  double top = base_top_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.frozen()[i] == 0) top = std::max(top, p.position()[i].y + p.radius()[i]);
  }
  const auto bins = static_cast<std::size_t>(std::ceil((top - base_top_) / s.profile_bin_width));
  DepthProfiles profiles(base_top_, s.profile_bin_width, std::max<std::size_t>(1, bins),
                         simulation_.box().length(0), simulation_.box().length(2));
  const std::int64_t total = whole_steps(simulation_, s.average_time);
  const std::int64_t every = whole_steps(simulation_, s.profile_interval);
  for (std::int64_t step = 0;;) {
    if (step % every == 0) profiles.sample(simulation_);
    if (step == total) break;
    const std::int64_t until = std::min(total, (step / every + 1) * every);
    run_monitored(simulation_, until - step, monitor, "average", k);
    step = until;
  }
  record.profile = cycle_profile(profiles, base_top_);
  return record;
}

std::vector<RheologyPoint> rheology_points(std::span<const CycleRecord> records,
                                           const RheologySweepSettings& settings) {
  std::vector<RheologyPoint> points;
  for (const CycleRecord& r : records) {
    const FlowProfile fp = average_profiles(std::span<const CycleRecord>(&r, 1));
    if (fp.y.empty()) continue;
    // The surface: where phi falls below half of its bulk (maximum) value.
    const double phi_bulk = *std::max_element(fp.phi.begin(), fp.phi.end());
    double surface = fp.y.back();
    for (std::size_t b = fp.y.size(); b-- > 0;) {
      if (fp.phi[b] >= 0.5 * phi_bulk) {
        surface = fp.y[b];
        break;
      }
    }
    for (std::size_t b = 0; b < fp.y.size(); ++b) {
      if (fp.y[b] < settings.exclude_base || fp.y[b] > surface - settings.exclude_surface) continue;
      if (!(fp.inertial_number[b] > 1e-4) || !(fp.pressure[b] > 0.0)) continue;
      points.push_back({fp.inertial_number[b], fp.friction[b], fp.phi[b]});
    }
  }
  return points;
}

}  // namespace segrheo::dem
