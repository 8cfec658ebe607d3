// ParticleStore: the state of every grain, one array per quantity (structure of arrays), indexed
// 0..size()-1. Grains are never removed, but they are reordered: Simulation sorts them by position
// now and then (spatial_order.hpp), so that grains close in space are close in memory. A grain's
// index therefore changes; its id (the index add_sphere gave it) does not. Code that follows a
// grain from one step to another (the intruders, the tracked grains) keeps ids and asks
// index_of(id) for the index each time.
//
// Units (docs/theory.md, "Units and coordinates"): length d_S, mass m_S, force m_S g, time
// sqrt(d_S/g). Grains are spheres of density rho_p = 6/pi, so a grain of diameter d has mass
// m = rho_p pi d^3 / 6 = d^3 (a small grain has mass 1) and moment of inertia
// I = (2/5) m r^2 = m d^2 / 10.
//
// A frozen grain (the bumpy base) takes part in contacts but is never moved by the integrator;
// contacts between two frozen grains are not even listed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "segrheo/dem/engine/vec3.hpp"

namespace segrheo::dem {

class ParticleStore {
 public:
  // Appends a sphere of the given diameter with the density rho_p = 6/pi; returns its id.
  // Throws std::invalid_argument for a diameter that is not positive and finite.
  std::size_t add_sphere(const Vec3& position, double diameter, int type = 0, bool frozen = false);

  // Sets the mass of grain i (the intruder protocol releases intruders with mass m_L, not r^3)
  // and keeps I = (2/5) m r^2 consistent with it. Throws std::invalid_argument unless mass > 0.
  void set_mass(std::size_t i, double mass);
  void set_frozen(std::size_t i, bool frozen);

  // The id of the grain at index i, and the index of the grain with a given id.
  [[nodiscard]] std::span<const std::size_t> id() const { return id_; }
  [[nodiscard]] std::size_t index_of(std::size_t id) const { return index_.at(id); }
  // Reorders the grains: index k then holds the grain that was at index order[k]. The arrays keep
  // their storage (spans and pointers to them stay valid). Throws std::invalid_argument unless
  // `order` is a permutation of 0..size()-1.
  void permute(std::span<const std::size_t> order);
  // Gives the grains at indices 0..size()-1 these ids (a restored checkpoint's); throws
  // std::invalid_argument unless `ids` is a permutation of 0..size()-1.
  void set_ids(std::span<const std::size_t> ids);

  [[nodiscard]] std::size_t size() const { return radius_.size(); }
  [[nodiscard]] bool empty() const { return radius_.empty(); }

  // Sets force and torque of every grain (or of grains [begin, end)) to zero: the start of each
  // force evaluation.
  void clear_forces() { clear_forces(0, size()); }
  void clear_forces(std::size_t begin, std::size_t end);

  // Per-quantity arrays; the spans cannot change the number of grains.
  std::span<Vec3> position() { return position_; }
  std::span<Vec3> velocity() { return velocity_; }
  std::span<Vec3> angular_velocity() { return angular_velocity_; }
  std::span<Vec3> force() { return force_; }
  std::span<Vec3> torque() { return torque_; }
  [[nodiscard]] std::span<const Vec3> position() const { return position_; }
  [[nodiscard]] std::span<const Vec3> velocity() const { return velocity_; }
  [[nodiscard]] std::span<const Vec3> angular_velocity() const { return angular_velocity_; }
  [[nodiscard]] std::span<const Vec3> force() const { return force_; }
  [[nodiscard]] std::span<const Vec3> torque() const { return torque_; }
  [[nodiscard]] std::span<const double> radius() const { return radius_; }
  [[nodiscard]] std::span<const double> mass() const { return mass_; }
  [[nodiscard]] std::span<const double> inertia() const { return inertia_; }
  // Mobilities: 1/m and 1/I, or 0 for a frozen grain, which no force moves. With them the reduced
  // mass of a contact is 1 / (1/m_i + 1/m_j), which against a frozen grain is the mobile grain's
  // own mass (LAMMPS's convention), without a branch.
  [[nodiscard]] std::span<const double> inverse_mass() const { return inverse_mass_; }
  [[nodiscard]] std::span<const double> inverse_inertia() const { return inverse_inertia_; }
  [[nodiscard]] std::span<const int> type() const { return type_; }
  // 1 for a frozen grain, 0 otherwise (bytes rather than vector<bool> so that a span exists).
  [[nodiscard]] std::span<const std::uint8_t> frozen() const { return frozen_; }

  [[nodiscard]] double max_radius() const;
  [[nodiscard]] std::size_t mobile_count() const;

 private:
  std::vector<Vec3> position_, velocity_, angular_velocity_, force_, torque_;
  void update_mobility(std::size_t i);

  std::vector<double> radius_, mass_, inertia_, inverse_mass_, inverse_inertia_;
  std::vector<int> type_;
  std::vector<std::uint8_t> frozen_;
  std::vector<std::size_t> id_, index_;  // index_[id_[i]] == i
};

}  // namespace segrheo::dem
