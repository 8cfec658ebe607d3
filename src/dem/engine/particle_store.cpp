#include "segrheo/dem/engine/particle_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "segrheo/dem/engine/units.hpp"

namespace segrheo::dem {

std::size_t ParticleStore::add_sphere(const Vec3& position, double diameter, int type,
                                      bool frozen) {
  if (!(diameter > 0.0) || !std::isfinite(diameter)) {
    throw std::invalid_argument("ParticleStore: diameter = " + std::to_string(diameter) +
                                ". Violated constraint: diameter > 0");
  }
  const double mass = sphere_mass(diameter);
  position_.push_back(position);
  velocity_.push_back({});
  angular_velocity_.push_back({});
  force_.push_back({});
  torque_.push_back({});
  radius_.push_back(0.5 * diameter);
  mass_.push_back(mass);
  inertia_.push_back(sphere_inertia(mass, 0.5 * diameter));
  inverse_mass_.push_back(0.0);
  inverse_inertia_.push_back(0.0);
  type_.push_back(type);
  frozen_.push_back(frozen ? 1 : 0);
  id_.push_back(index_.size());
  index_.push_back(index_.size());
  update_mobility(radius_.size() - 1);
  return radius_.size() - 1;
}

namespace {

bool is_permutation(std::span<const std::size_t> order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<std::uint8_t> seen(n, 0);
  for (const std::size_t k : order) {
    if (k >= n || seen[k] != 0) return false;
    seen[k] = 1;
  }
  return true;
}

// a[k] = old a[order[k]], in a's own storage.
template <class T>
void gather(std::vector<T>& a, std::span<const std::size_t> order, std::vector<T>& scratch) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) scratch[k] = a[order[k]];
  std::copy(scratch.begin(), scratch.end(), a.begin());
}

}  // namespace

void ParticleStore::permute(std::span<const std::size_t> order) {
  if (!is_permutation(order, size())) {
    throw std::invalid_argument("ParticleStore::permute: not a permutation of the grains");
  }
  std::vector<Vec3> vectors;
  for (auto* a : {&position_, &velocity_, &angular_velocity_, &force_, &torque_}) {
    gather(*a, order, vectors);
  }
  std::vector<double> scalars;
  for (auto* a : {&radius_, &mass_, &inertia_, &inverse_mass_, &inverse_inertia_}) {
    gather(*a, order, scalars);
  }
  std::vector<int> types;
  gather(type_, order, types);
  std::vector<std::uint8_t> flags;
  gather(frozen_, order, flags);
  std::vector<std::size_t> ids;
  gather(id_, order, ids);
  for (std::size_t i = 0; i < id_.size(); ++i) index_[id_[i]] = i;
}

void ParticleStore::set_ids(std::span<const std::size_t> ids) {
  if (!is_permutation(ids, size())) {
    throw std::invalid_argument("ParticleStore::set_ids: the ids are not a permutation");
  }
  id_.assign(ids.begin(), ids.end());
  for (std::size_t i = 0; i < id_.size(); ++i) index_[id_[i]] = i;
}

void ParticleStore::update_mobility(std::size_t i) {
  inverse_mass_[i] = frozen_[i] != 0 ? 0.0 : 1.0 / mass_[i];
  inverse_inertia_[i] = frozen_[i] != 0 ? 0.0 : 1.0 / inertia_[i];
}

void ParticleStore::set_mass(std::size_t i, double mass) {
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    throw std::invalid_argument("ParticleStore: mass = " + std::to_string(mass) +
                                ". Violated constraint: mass > 0");
  }
  mass_.at(i) = mass;
  inertia_[i] = sphere_inertia(mass, radius_[i]);
  update_mobility(i);
}

void ParticleStore::set_frozen(std::size_t i, bool frozen) {
  frozen_.at(i) = frozen ? 1 : 0;
  update_mobility(i);
}

void ParticleStore::clear_forces(std::size_t begin, std::size_t end) {
  const auto first = static_cast<std::ptrdiff_t>(begin);
  const auto last = static_cast<std::ptrdiff_t>(end);
  std::fill(force_.begin() + first, force_.begin() + last, Vec3{});
  std::fill(torque_.begin() + first, torque_.begin() + last, Vec3{});
}

double ParticleStore::max_radius() const {
  return radius_.empty() ? 0.0 : *std::max_element(radius_.begin(), radius_.end());
}

std::size_t ParticleStore::mobile_count() const {
  return static_cast<std::size_t>(std::count(frozen_.begin(), frozen_.end(), std::uint8_t{0}));
}

}  // namespace segrheo::dem
