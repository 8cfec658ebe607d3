#include "segrheo/dem/mixture_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segrheo/dem/chute_scene.hpp"
#include "segrheo/dem/depth_profiles.hpp"

namespace segrheo::dem {

MixtureRun::MixtureRun(Simulation& simulation, double base_top, const MixtureRunSettings& settings)
    : simulation_(simulation), base_top_(base_top), settings_(settings) {
  for (const double t : {settings_.start_time, settings_.window_time, settings_.profile_interval}) {
    (void)whole_steps(simulation_, t);
  }
  if (!(settings_.window_time > 0.0) || !(settings_.profile_interval > 0.0) ||
      !(settings_.profile_bin_width > 0.0)) {
    throw std::invalid_argument("MixtureRun: window, interval and bin width must be > 0");
  }
}

CycleRecord MixtureRun::run_window(int k, const ProtocolMonitor& monitor) {
  const auto& s = settings_;
  if (k == 0) advance(simulation_, s.start_time, monitor, "start-up", k);
  CycleRecord record;
  record.cycle = k;
  record.start_time = simulation_.time();
  const ParticleStore& p = simulation_.particles();
  double top = base_top_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.frozen()[i] == 0) top = std::max(top, p.position()[i].y + p.radius()[i]);
  }
  // One bin of margin above the present surface: the layer dilates as it flows.
  const auto bins =
      static_cast<std::size_t>(std::ceil((top - base_top_) / s.profile_bin_width)) + 1;
  DepthProfiles profiles(base_top_, s.profile_bin_width, bins, simulation_.box().length(0),
                         simulation_.box().length(2), kLargeType);
  const std::int64_t total = whole_steps(simulation_, s.window_time);
  const std::int64_t every = whole_steps(simulation_, s.profile_interval);
  double energy = 0.0;
  int energy_samples = 0;
  for (std::int64_t step = 0;;) {
    if (step % every == 0) {
      profiles.sample(simulation_);
      energy += kinetic_energy_per_grain(simulation_);
      ++energy_samples;
    }
    if (step == total) break;
    const std::int64_t until = std::min(total, (step / every + 1) * every);
    run_monitored(simulation_, until - step, monitor, "average", k);
    step = until;
  }
  record.kinetic_energy = energy / energy_samples;
  record.hold_duration = s.window_time;
  record.profile = cycle_profile(profiles, base_top_);
  return record;
}

SpeciesCentres species_centres(const CycleProfile& p) {
  if (p.large_fraction.size() != p.y.size()) {
    throw std::invalid_argument("species_centres: the profile has no f_L");
  }
  double vl = 0.0, yl = 0.0, vs = 0.0, ys = 0.0;
  for (std::size_t b = 0; b < p.y.size(); ++b) {
    const double large = p.phi[b] * p.large_fraction[b], small = p.phi[b] - large;
    vl += large;
    yl += large * p.y[b];
    vs += small;
    ys += small * p.y[b];
  }
  return {vl > 0.0 ? yl / vl : 0.0, vs > 0.0 ? ys / vs : 0.0};
}

}  // namespace segrheo::dem
