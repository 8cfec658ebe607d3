// IntruderHold: the forces that keep the intruders of the paper's protocol (docs/theory.md, "DEM
// scene and protocol") at one height and apart while the flow around them reaches steady state:
//   tether     F_y = -k_t (y_i - y_t)                       on every intruder i          (IH1)
//   repulsion  F = k_r (R - |r_ij|) r_ij / |r_ij|  for |r_ij| < R, r_ij = x_i - x_j    (IH2)
//              (nearest periodic image), between every pair of intruders
// Both are weak against the contact forces (k_t ~ 10 m_S g / d_S against k_n = 2e5) so that the
// intruders flow with the layer; (IH1) acts along y only, so the downslope motion is free.
// The protocol switches both off at release (Simulation::set_external_force with an empty
// function).
#pragma once

#include <cstddef>
#include <vector>

#include "segrheo/dem/engine/box.hpp"
#include "segrheo/dem/engine/particle_store.hpp"

namespace segrheo::dem {

struct IntruderHoldSettings {
  double tether_height = 10.5;       // y_t, absolute y of the tether (base top + 10.5 [paper])
  double tether_stiffness = 10.0;    // k_t, m_S g / d_S [assumed: "a small spring force"]
  double repulsion_range = 6.0;      // R, d_S [assumed]
  double repulsion_stiffness = 2.0;  // k_r, m_S g / d_S [assumed: "a small repulsive force"]
};

class IntruderHold {
 public:
  // Throws std::invalid_argument for negative stiffnesses or range, or an empty id list.
  IntruderHold(std::vector<std::size_t> intruders, const IntruderHoldSettings& settings);
  // Adds (IH1) and (IH2) to the forces of the intruders.
  void operator()(ParticleStore& particles, const Box& box) const;

 private:
  std::vector<std::size_t> ids_;
  IntruderHoldSettings settings_;
};

}  // namespace segrheo::dem
