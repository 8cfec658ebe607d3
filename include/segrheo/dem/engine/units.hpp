// The DEM's units and the grain constants that follow from them (docs/theory.md, "Units and
// coordinates"): length d_S, mass m_S, acceleration g, time sqrt(d_S/g); particle density
// rho_p = 6/pi, so that a grain of diameter d has mass d^3 and a small grain (d = 1) has mass 1.
#pragma once

#include <numbers>

#include "segrheo/units.hpp"

namespace segrheo::dem {

using segrheo::kParticleDensity;  // rho_p = 6/pi, m_S / d_S^3

// m = rho_p (pi/6) d^3 = d^3 for rho_p = 6/pi.
constexpr double sphere_mass(double diameter) {
  return kParticleDensity * std::numbers::pi / 6.0 * diameter * diameter * diameter;
}
// Solid sphere: I = (2/5) m r^2 (the value LAMMPS's fix nve/sphere uses).
constexpr double sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

}  // namespace segrheo::dem
