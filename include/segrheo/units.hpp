// The paper's units (docs/theory.md, "Units and coordinates"): length d_S, mass m_S, force m_S g,
// hence time sqrt(d_S/g) and g = 1. The one constant that follows, shared by the continuum and
// the DEM: grains of equal density rho_p = 6/pi, so that a grain of diameter d has mass d^3.
#pragma once

#include <numbers>

namespace segrheo {

inline constexpr double kParticleDensity = 6.0 / std::numbers::pi;  // rho_p, m_S / d_S^3

}  // namespace segrheo
