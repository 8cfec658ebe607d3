#include "segrheo/dem/engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "segrheo/dem/engine/blow_up_error.hpp"
#include "segrheo/dem/engine/spatial_order.hpp"
#include "segrheo/dem/engine/step_seam.hpp"
#include "threaded_run.hpp"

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
      forces_(HookeHistory(settings.contact)),
      gravity_(settings.incline, settings.g),
      integrator_(settings.dt) {
  if (settings.sort_every < 0) {
    throw std::invalid_argument("Simulation: sort_every = " + std::to_string(settings.sort_every) +
                                ". Violated constraint: sort_every >= 0");
  }
  if (!(settings.max_overlap_fraction > 0.0)) {
    throw std::invalid_argument(
        "Simulation: max_overlap_fraction = " + number(settings.max_overlap_fraction) +
        ". Violated constraint: max_overlap_fraction > 0");
  }
  set_threads(settings.threads);
}

void Simulation::set_threads(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("Simulation: threads = " + std::to_string(threads) +
                                ". Violated constraint: threads >= 1");
  }
#ifdef _OPENMP
  settings_.threads = threads;
#else
  settings_.threads = 1;
#endif
}

Simulation::Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings)
    : Simulation(std::move(particles), box, settings, Restored{}) {
  check_finite();
  box_.wrap(particles_.position());
  list_.build(particles_, box_, cells_);
  history_.reset(list_);
  compute_forces(false);
}

bool Simulation::sort_due() const {
  // The build about to happen is number builds() + 1; builds() is saved in checkpoints, so a
  // resumed run sorts at the same steps.
  return settings_.sort_every > 0 && (list_.builds() + 1) % settings_.sort_every == 0;
}

void Simulation::sort_grains() {
  const auto radius = particles_.radius();
  const double smallest = *std::min_element(radius.begin(), radius.end());
  const auto order = spatial_order(particles_, 2.0 * smallest + settings_.skin);
  particles_.permute(order);
  renumber(list_, history_, order);
}

void Simulation::rebuild() {
  box_.wrap(particles_.position());
  if (sort_due()) sort_grains();
  spare_list_.build(particles_, box_, cells_, &list_);
  history_.carry_over(list_, spare_list_);
  std::swap(list_, spare_list_);
}

void Simulation::compute_forces(bool update_history) {
  particles_.clear_forces();
  overlap_ = forces_.add(particles_, box_, list_, history_, settings_.dt, update_history);
  gravity_.add(particles_);
  if (external_) external_(particles_, box_);
  check_overlap();
}

void Simulation::check_overlap() const {
  if (overlap_.deepest > settings_.max_overlap_fraction) {
    // Reported by id, which a sort does not change (the index may differ between runs).
    const auto i = static_cast<int>(particles_.id()[static_cast<std::size_t>(overlap_.i)]);
    const auto j = static_cast<int>(particles_.id()[static_cast<std::size_t>(overlap_.j)]);
    throw BlowUpError(step_, i, j,
                      "overlap of particles " + std::to_string(i) + " and " + std::to_string(j) +
                          " is " + number(overlap_.deepest) + " of r_i + r_j (limit " +
                          number(settings_.max_overlap_fraction) +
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
      const auto id = static_cast<int>(particles_.id()[i]);
      throw BlowUpError(step_, id, -1,
                        "particle " + std::to_string(id) +
                            " has a non-finite position, velocity or angular velocity");
    }
  }
}

void Simulation::serial_run(std::int64_t steps) {
  // The first half of the first step; the rest of each step and the first half of the next one
  // go in one pass (step_seam.hpp) unless the step needs every sum first.
  integrator_.initial_integrate(particles_);
  bool moved = list_.needs_rebuild(particles_.position());
  particles_.clear_forces();
  for (std::int64_t s = 0; s < steps; ++s) {
    ++step_;
    if (moved) {
      check_finite();
      rebuild();
    }
    overlap_ = forces_.add(particles_, box_, list_, history_, settings_.dt, true);
    const bool last_step = s + 1 == steps;
    if (last_step || external_ || overlap_.deepest > settings_.max_overlap_fraction) {
      gravity_.add(particles_);
      if (external_) external_(particles_, box_);
      check_overlap();
      integrator_.final_integrate(particles_);
      if (last_step) break;
      integrator_.initial_integrate(particles_);
      moved = list_.needs_rebuild(particles_.position());
      particles_.clear_forces();
    } else {
      moved = close_and_open_step(particles_, 0, particles_.size(), gravity_, integrator_, list_);
    }
  }
}

void Simulation::split_blocks() {
  const bool measured =
      std::all_of(speeds_.begin(), speeds_.end(), [](double v) { return v > 0.0; });
  if (measured) {
    blocks_.split(speeds_);
  } else {
    blocks_.split(std::vector<double>(speeds_.size(), 1.0));
  }
}

void Simulation::set_incline(double incline_radians) {
  gravity_ = Gravity(incline_radians, settings_.g);
  settings_.incline = incline_radians;
}

void Simulation::run(std::int64_t steps) {
  if (settings_.threads > 1 && steps > 0) {
    ThreadedRun(*this).run(steps);
    return;
  }
  threads_used_ = 1;
  if (steps > 0) serial_run(steps);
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
