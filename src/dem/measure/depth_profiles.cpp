#include "segrheo/dem/measure/depth_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "segrheo/dem/engine/units.hpp"

namespace segrheo::dem {

DepthProfiles::DepthProfiles(double y_min, double bin_width, std::size_t bins, double lx, double lz,
                             std::vector<int> tracked_types)
    : y_min_(y_min),
      dy_(bin_width),
      bins_(bins),
      area_(lx * lz),
      tracked_types_(std::move(tracked_types)) {
  if (!std::isfinite(y_min) || !std::isfinite(bin_width) || bin_width <= 0.0 || bins == 0 ||
      !std::isfinite(area_) || !(lx > 0.0) || !(lz > 0.0)) {
    throw std::invalid_argument("DepthProfiles: need finite y_min, dy > 0, bins > 0, lx, lz > 0");
  }
  for (std::size_t k = 0; k < tracked_types_.size(); ++k) {
    const int type = tracked_types_[k];
    if (type < 0) throw std::invalid_argument("DepthProfiles: a tracked type must be >= 0");
    if (slot_of_type_.size() <= static_cast<std::size_t>(type))
      slot_of_type_.resize(static_cast<std::size_t>(type) + 1, -1);
    slot_of_type_[static_cast<std::size_t>(type)] = static_cast<int>(k);
  }
  reset();
}

void DepthProfiles::reset() {
  samples_ = 0;
  for (std::vector<double>* v : {&volume_, &volume_vx_, &mass_, &mass_vx_, &mass_vy_, &mass_vxvy_,
                                 &mass_vyvy_, &contact_xy_, &contact_yy_}) {
    v->assign(bins_, 0.0);
  }
  volume_tracked_.assign(tracked_types_.size(), std::vector<double>(bins_, 0.0));
}

double DepthProfiles::bin_centre(std::size_t b) const {
  return y_min_ + (static_cast<double>(b) + 0.5) * dy_;
}

// (DP1): the cross-section of the sphere at height y is pi (r^2 - (y - c)^2), whose integral from
// t_0 to t_1 (t = y - c clamped to [-r, r]) is pi [r^2 t - t^3 / 3].
double DepthProfiles::sphere_slab_volume(double c, double r, double a, double b) {
  const double t0 = std::clamp(a - c, -r, r);
  const double t1 = std::clamp(b - c, -r, r);
  if (t1 <= t0) return 0.0;
  const auto primitive = [r](double t) { return r * r * t - t * t * t / 3.0; };
  return std::numbers::pi * (primitive(t1) - primitive(t0));
}

void DepthProfiles::add_branch(double y_i, double y_j, double sxy, double syy) {
  const double lo = std::min(y_i, y_j), hi = std::max(y_i, y_j);
  const double length = hi - lo;
  const double top = y_min_ + static_cast<double>(bins_) * dy_;
  if (length < 1e-12 * dy_) {  // horizontal branch: all of it in the bin of its height
    if (lo < y_min_ || lo >= top) return;
    const auto b = static_cast<std::size_t>((lo - y_min_) / dy_);
    contact_xy_[std::min(b, bins_ - 1)] += sxy;
    contact_yy_[std::min(b, bins_ - 1)] += syy;
    return;
  }
  const double from = std::max(lo, y_min_), to = std::min(hi, top);
  if (to <= from) return;
  auto b = static_cast<std::size_t>((from - y_min_) / dy_);
  for (; b < bins_; ++b) {
    const double a = y_min_ + static_cast<double>(b) * dy_;
    if (a >= to) break;
    const double inside = std::min(to, a + dy_) - std::max(from, a);
    if (inside <= 0.0) continue;
    const double fraction = inside / length;
    contact_xy_[b] += fraction * sxy;
    contact_yy_[b] += fraction * syy;
  }
}

void DepthProfiles::sample(const Simulation& simulation) {
  const ParticleStore& p = simulation.particles();
  const auto x = p.position();
  const auto v = p.velocity();
  const auto w = p.angular_velocity();
  const auto radius = p.radius();
  const auto mass = p.mass();
  const auto inverse_mass = p.inverse_mass();
  const double top = y_min_ + static_cast<double>(bins_) * dy_;

  for (std::size_t i = 0; i < p.size(); ++i) {
    const double c = x[i].y, r = radius[i];
    const auto type = static_cast<std::size_t>(p.type()[i]);
    std::vector<double>* tracked =
        type < slot_of_type_.size() && slot_of_type_[type] >= 0
            ? &volume_tracked_[static_cast<std::size_t>(slot_of_type_[type])]
            : nullptr;
    // Volumes cut by the bins the sphere spans (DP1, DP2).
    if (c + r > y_min_ && c - r < top) {
      const auto first = static_cast<std::size_t>(std::max(0.0, (c - r - y_min_) / dy_));
      for (std::size_t b = first; b < bins_; ++b) {
        const double a = y_min_ + static_cast<double>(b) * dy_;
        if (a >= c + r) break;
        const double cut = sphere_slab_volume(c, r, a, a + dy_);
        volume_[b] += cut;
        volume_vx_[b] += cut * v[i].x;
        if (tracked != nullptr) (*tracked)[b] += cut;
      }
    }
    // Kinetic stress by centre (DP4); frozen grains do not move and are left out.
    if (p.frozen()[i] != 0 || c < y_min_ || c >= top) continue;
    const auto b = std::min(bins_ - 1, static_cast<std::size_t>((c - y_min_) / dy_));
    mass_[b] += mass[i];
    mass_vx_[b] += mass[i] * v[i].x;
    mass_vy_[b] += mass[i] * v[i].y;
    mass_vxvy_[b] += mass[i] * v[i].x * v[i].y;
    mass_vyvy_[b] += mass[i] * v[i].y * v[i].y;
  }

  // Contact stress (DP4): each touching listed pair's force, re-evaluated without advancing the
  // history (a copy of the shear is passed).
  const NeighbourList& list = simulation.neighbours();
  const auto offsets = list.offsets();
  const auto partners = list.partners();
  const auto shear = simulation.history().shear();
  const HookeHistory& law = simulation.contact_law();
  const Box& box = simulation.box();
  const double dt = simulation.settings().dt;
  for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
    for (auto k = static_cast<std::size_t>(offsets[i]);
         k < static_cast<std::size_t>(offsets[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(partners[k]);
      const double mobility = inverse_mass[i] + inverse_mass[j];
      if (mobility == 0.0) continue;  // two frozen grains exert no force (never listed normally)
      const Vec3 d = box.minimum_image(x[i] - x[j]);
      const double rsq = norm2(d);
      const double radius_sum = radius[i] + radius[j];
      if (rsq >= radius_sum * radius_sum) continue;
      Vec3 s = shear[k];
      const PairForce pf =
          law.evaluate(d, rsq, radius_sum, v[i] - v[j], radius[i] * w[i] + radius[j] * w[j],
                       1.0 / mobility, dt, false, s);
      add_branch(x[i].y, x[i].y - d.y, pf.force.x * d.y, pf.force.y * d.y);
    }
  }
  ++samples_;
}

double DepthProfiles::bin_volume_total() const {
  return static_cast<double>(samples_) * area_ * dy_;
}

double DepthProfiles::packing_fraction(std::size_t b) const {
  return samples_ == 0 ? 0.0 : volume_.at(b) / bin_volume_total();
}

double DepthProfiles::velocity(std::size_t b) const {
  return volume_.at(b) > 0.0 ? volume_vx_[b] / volume_[b] : 0.0;
}

double DepthProfiles::type_fraction(std::size_t b, std::size_t k) const {
  return volume_.at(b) > 0.0 ? volume_tracked_.at(k)[b] / volume_[b] : 0.0;
}

double DepthProfiles::shear_rate(std::size_t b) const {
  if (bins_ < 2) return 0.0;
  if (b == 0) return (velocity(1) - velocity(0)) / dy_;
  if (b + 1 == bins_) return (velocity(b) - velocity(b - 1)) / dy_;
  return (velocity(b + 1) - velocity(b - 1)) / (2.0 * dy_);
}

double DepthProfiles::kinetic_stress_yy(std::size_t b) const {
  if (samples_ == 0 || mass_.at(b) <= 0.0) return 0.0;
  return (mass_vyvy_[b] - mass_vy_[b] * mass_vy_[b] / mass_[b]) / bin_volume_total();
}

double DepthProfiles::stress_xy(std::size_t b) const {
  if (samples_ == 0) return 0.0;
  double kinetic = 0.0;
  if (mass_.at(b) > 0.0) kinetic = mass_vxvy_[b] - mass_vx_[b] * mass_vy_[b] / mass_[b];
  return (kinetic + contact_xy_[b]) / bin_volume_total();
}

double DepthProfiles::stress_yy(std::size_t b) const {
  if (samples_ == 0) return 0.0;
  return kinetic_stress_yy(b) + contact_yy_.at(b) / bin_volume_total();
}

double DepthProfiles::friction(std::size_t b) const {
  const double p = pressure(b);
  return p != 0.0 ? shear_stress(b) / p : 0.0;
}

double DepthProfiles::viscosity(std::size_t b) const {
  const double g = shear_rate(b);
  return g != 0.0 ? shear_stress(b) / g : 0.0;
}

// (DP5)
double DepthProfiles::inertial_number(std::size_t b, double diameter) const {
  const double p = pressure(b);
  return p > 0.0 ? shear_rate(b) * diameter / std::sqrt(p / kParticleDensity) : 0.0;
}

}  // namespace segrheo::dem
