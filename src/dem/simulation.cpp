#include "segrheo/dem/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "segrheo/dem/blow_up_error.hpp"

namespace segrheo::dem {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

Simulation::Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings,
                       Restored)
    : settings_(settings),
      particles_(std::move(particles)),
      box_(box),
      list_(settings.skin),
      spare_list_(settings.skin),
      forces_(HookeHistory(settings.contact), settings.threads),
      gravity_(settings.incline, settings.g),
      integrator_(settings.dt) {
  if (!(settings.max_overlap_fraction > 0.0)) {
    throw std::invalid_argument(
        "Simulation: max_overlap_fraction = " + number(settings.max_overlap_fraction) +
        ". Violated constraint: max_overlap_fraction > 0");
  }
}

Simulation::Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings)
    : Simulation(std::move(particles), box, settings, Restored{}) {
  check_finite();
  box_.wrap(particles_.position());
  list_.build(particles_, box_, cells_);
  history_.reset(list_);
  compute_forces(false);
}

void Simulation::rebuild() {
  box_.wrap(particles_.position());
  spare_list_.build(particles_, box_, cells_, &list_);
  history_.carry_over(list_, spare_list_);
  std::swap(list_, spare_list_);
}

void Simulation::compute_forces(bool update_history) {
  particles_.clear_forces(forces_.threads());
  overlap_ = forces_.add(particles_, box_, list_, history_, settings_.dt, update_history);
  gravity_.add(particles_, forces_.threads());
  if (external_) external_(particles_, box_);
  if (overlap_.deepest > settings_.max_overlap_fraction) {
    throw BlowUpError(step_, overlap_.i, overlap_.j,
                      "overlap of particles " + std::to_string(overlap_.i) + " and " +
                          std::to_string(overlap_.j) + " is " + number(overlap_.deepest) +
                          " of r_i + r_j (limit " + number(settings_.max_overlap_fraction) +
                          "): dt too long for k_n and the impact speed?");
  }
}

void Simulation::check_finite() const {
  const auto x = particles_.position();
  const auto v = particles_.velocity();
  const auto w = particles_.angular_velocity();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    // One test per grain: a NaN or an infinity anywhere makes the sum non-finite.
    const double sum =
        x[i].x + x[i].y + x[i].z + v[i].x + v[i].y + v[i].z + w[i].x + w[i].y + w[i].z;
    if (!std::isfinite(sum)) {
      throw BlowUpError(step_, static_cast<int>(i), -1,
                        "particle " + std::to_string(i) +
                            " has a non-finite position, velocity or angular velocity");
    }
  }
}

void Simulation::step() {
  const int threads = forces_.threads();
  integrator_.initial_integrate(particles_, threads);
  ++step_;
  if (list_.needs_rebuild(particles_.position(), threads)) {
    check_finite();
    rebuild();
  }
  compute_forces(true);
  integrator_.final_integrate(particles_, threads);
}

void Simulation::set_incline(double incline_radians) {
  gravity_ = Gravity(incline_radians, settings_.g);
  settings_.incline = incline_radians;
}

void Simulation::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

EnergyBreakdown Simulation::energy() const {
  EnergyBreakdown e;
  const auto x = particles_.position();
  const auto v = particles_.velocity();
  const auto w = particles_.angular_velocity();
  const auto m = particles_.mass();
  const auto inertia = particles_.inertia();
  const auto radius = particles_.radius();
  const auto frozen = particles_.frozen();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (frozen[i] != 0) continue;
    e.translational += 0.5 * m[i] * norm2(v[i]);
    e.rotational += 0.5 * inertia[i] * norm2(w[i]);
    e.gravitational -= m[i] * dot(gravity_.acceleration(), x[i]);
  }
  const auto offsets = list_.offsets();
  const auto partners = list_.partners();
  const auto shear = history_.shear();
  for (std::size_t i = 0; i < list_.rows(); ++i) {
    for (auto k = static_cast<std::size_t>(offsets[i]);
         k < static_cast<std::size_t>(offsets[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(partners[k]);
      const double r = norm(box_.minimum_image(x[i] - x[j]));
      const double overlap = radius[i] + radius[j] - r;
      if (overlap > 0.0) e.elastic += forces_.law().elastic_energy(overlap, shear[k]);
    }
  }
  return e;
}

}  // namespace segrheo::dem
