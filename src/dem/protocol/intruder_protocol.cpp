#include "segrheo/dem/protocol/intruder_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "segrheo/dem/measure/depth_profiles.hpp"
#include "segrheo/dem/measure/diffusivity.hpp"
#include "segrheo/dem/measure/steady_flow.hpp"
#include "segrheo/dem/measure/trajectory_recorder.hpp"

namespace segrheo::dem {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

void validate(const IntruderProtocolSettings& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (s.masses.empty()) throw std::invalid_argument("IntruderProtocol: no release masses");
  for (const double m : s.masses) {
    if (!positive(m)) throw std::invalid_argument("IntruderProtocol: release masses must be > 0");
  }
  if (!non_negative(s.start_time) || !non_negative(s.start_hold_time) ||
      !non_negative(s.hold_time) || !positive(s.max_hold_time) || !positive(s.ke_window) ||
      !positive(s.ke_sample_interval) || !positive(s.ke_tolerance) || !positive(s.track_time) ||
      !positive(s.sample_interval) || !positive(s.profile_interval) ||
      !positive(s.profile_bin_width) || !positive(s.msd_band) || !positive(s.msd_time) ||
      !positive(s.msd_interval) || !non_negative(s.msd_fit_from) || !positive(s.tether_height) ||
      !std::isfinite(s.start_incline_degrees) || !std::isfinite(s.incline_degrees)) {
    throw std::invalid_argument("IntruderProtocol: times, intervals and heights must be > 0");
  }
  if (s.msd_time > s.track_time) {
    throw std::invalid_argument("IntruderProtocol: msd_time longer than track_time");
  }
  if (s.ke_window < s.ke_sample_interval) {
    throw std::invalid_argument("IntruderProtocol: ke_window shorter than ke_sample_interval");
  }
}

}  // namespace

CycleProfile cycle_profile(const DepthProfiles& profiles, double base_top) {
  CycleProfile out;
  for (std::size_t b = 0; b < profiles.bins(); ++b) {
    out.y.push_back(profiles.bin_centre(b) - base_top);
    out.phi.push_back(profiles.packing_fraction(b));
    out.u.push_back(profiles.velocity(b));
    out.stress_xy.push_back(profiles.stress_xy(b));
    out.stress_yy.push_back(profiles.stress_yy(b));
    if (!profiles.tracked_types().empty())
      out.large_fraction.push_back(profiles.type_fraction(b, profiles.tracked_types().size() - 1));
  }
  if (profiles.tracked_types().size() > 1) {
    out.species_fractions.resize(profiles.tracked_types().size());
    for (std::size_t k = 0; k < out.species_fractions.size(); ++k)
      for (std::size_t b = 0; b < profiles.bins(); ++b)
        out.species_fractions[k].push_back(profiles.type_fraction(b, k));
  }
  return out;
}

IntruderProtocol::IntruderProtocol(Simulation& simulation, std::vector<std::size_t> intruders,
                                   double base_top, const IntruderProtocolSettings& settings)
    : simulation_(simulation),
      intruders_(std::move(intruders)),
      base_top_(base_top),
      settings_(settings) {
  validate(settings_);
  if (intruders_.empty()) throw std::invalid_argument("IntruderProtocol: no intruders");
  const ParticleStore& p = simulation_.particles();
  for (const std::size_t id : intruders_) {
    if (id >= p.size() || p.frozen()[p.index_of(id)] != 0) {
      throw std::invalid_argument("IntruderProtocol: intruder " + std::to_string(id) +
                                  " is not a mobile grain of the simulation");
    }
  }
  // Every interval must be a whole number of steps, so that samples fall on steps exactly.
  for (const double t : {settings_.start_time, settings_.ke_sample_interval, settings_.track_time,
                         settings_.sample_interval, settings_.profile_interval, settings_.msd_time,
                         settings_.msd_interval}) {
    (void)steps_for(t);
  }
}

std::int64_t IntruderProtocol::steps_for(double duration) const {
  return whole_steps(simulation_, duration);
}

double IntruderProtocol::kinetic_energy() const { return kinetic_energy_per_grain(simulation_); }

void IntruderProtocol::start_up(const ProtocolMonitor& monitor) {
  simulation_.set_incline(radians(settings_.start_incline_degrees));
  advance(simulation_, settings_.start_time, monitor, "start-up", 0);
  simulation_.set_incline(radians(settings_.incline_degrees));
}

CycleRecord IntruderProtocol::run_cycle(int cycle, const ProtocolMonitor& monitor) {
  const IntruderProtocolSettings& s = settings_;
  ParticleStore& p = simulation_.particles();
  CycleRecord record;
  record.cycle = cycle;

  // Hold: same-density intruders, tethered and kept apart, until the kinetic energy is steady.
  for (const std::size_t id : intruders_) {
    const std::size_t i = p.index_of(id);
    const double d = 2.0 * p.radius()[i];
    p.set_mass(i, d * d * d);
  }
  const double tether_y = base_top_ + s.tether_height;
  simulation_.set_external_force(IntruderHold(
      intruders_, {tether_y, s.tether_stiffness, s.repulsion_range, s.repulsion_stiffness}));
  SteadyFlowSettings steady;
  steady.min_time = cycle == 0 ? s.start_hold_time : s.hold_time;
  steady.max_time = s.max_hold_time;
  steady.window = s.ke_window;
  steady.sample_interval = s.ke_sample_interval;
  steady.tolerance = s.ke_tolerance;
  const SteadyFlowResult held =
      run_until_steady(simulation_, steady, monitor, "hold", cycle,
                       "IntruderProtocol, cycle " + std::to_string(cycle));
  record.kinetic_energy = held.kinetic_energy;
  record.hold_duration = held.duration;

  // Release: forces off, masses m_L.
  simulation_.set_external_force({});
  const std::size_t n_masses = s.masses.size();
  for (std::size_t k = 0; k < intruders_.size(); ++k) {
    p.set_mass(p.index_of(intruders_[k]),
               s.masses[(k + static_cast<std::size_t>(cycle)) % n_masses]);
  }
  record.start_time = simulation_.time();

  // The small grains near the tether for the mean-square displacement: every k-th of those in
  // the band, so that they are spread over the box. By id, so that the choice does not depend
  // on the grains' order in memory.
  std::vector<std::size_t> band;
  const auto x = p.position();
  double top = base_top_;
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = p.index_of(id);
    if (p.frozen()[i] != 0) continue;
    top = std::max(top, x[i].y + p.radius()[i]);
    if (std::find(intruders_.begin(), intruders_.end(), id) != intruders_.end()) continue;
    if (std::abs(x[i].y - tether_y) < s.msd_band) band.push_back(id);
  }
  std::vector<std::size_t> followed;
  const std::size_t stride =
      std::max<std::size_t>(1, band.size() / std::max<std::size_t>(1, s.msd_grains));
  for (std::size_t k = 0; k < band.size() && followed.size() < s.msd_grains; k += stride) {
    followed.push_back(band[k]);
  }

  TrajectoryRecorder intruders(intruders_);
  const auto bins = static_cast<std::size_t>(std::ceil((top - base_top_) / s.profile_bin_width));
  DepthProfiles profiles(base_top_, s.profile_bin_width, std::max<std::size_t>(1, bins),
                         simulation_.box().length(0), simulation_.box().length(2));
  const std::int64_t total = steps_for(s.track_time);
  const std::int64_t every_sample = steps_for(s.sample_interval);
  const std::int64_t every_profile = steps_for(s.profile_interval);
  const std::int64_t every_msd = steps_for(s.msd_interval);
  const std::int64_t msd_steps = steps_for(s.msd_time);
  TrajectoryRecorder msd(followed.empty() ? std::vector<std::size_t>{intruders_.front()}
                                          : followed);
  const bool msd_on = !followed.empty();
  for (std::int64_t step = 0;;) {
    if (step % every_sample == 0) intruders.record(simulation_);
    if (step % every_profile == 0) profiles.sample(simulation_);
    if (msd_on && step <= msd_steps && step % every_msd == 0) msd.record(simulation_);
    if (step == total) break;
    // Run to the next sample of any kind in one go.
    const auto next = [step](std::int64_t every) { return (step / every + 1) * every; };
    std::int64_t until = std::min({total, next(every_sample), next(every_profile)});
    if (msd_on && step < msd_steps) until = std::min(until, next(every_msd));
    run_monitored(simulation_, until - step, monitor, "track", cycle);
    step = until;
  }

  for (std::size_t k = 0; k < intruders_.size(); ++k) {
    IntruderTrajectory trajectory;
    trajectory.cycle = cycle;
    trajectory.intruder = k;
    trajectory.mass = p.mass()[p.index_of(intruders_[k])];
    trajectory.diameter = 2.0 * p.radius()[p.index_of(intruders_[k])];
    for (std::size_t f = 0; f < intruders.frames(); ++f) {
      // From the frame index, so that every cycle has the same time grid to the bit.
      trajectory.t.push_back(static_cast<double>(f) * s.sample_interval);
      trajectory.y.push_back(intruders.y(f, k) - base_top_);
    }
    record.trajectories.push_back(std::move(trajectory));
  }
  record.profile = cycle_profile(profiles, base_top_);
  if (!followed.empty() && msd.frames() > 2) {
    const auto lags = mean_square_displacement(msd, msd.frames() - 1);
    const auto first = static_cast<std::size_t>(std::lround(s.msd_fit_from / s.msd_interval));
    record.msd_diffusion = diffusion_coefficient(lags, std::max<std::size_t>(1, first));
    record.msd_tracked = followed.size();
  }
  return record;
}

}  // namespace segrheo::dem
