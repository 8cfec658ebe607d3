// The ternary of cases/ternary_equal_volumes.yaml (sizes 1, 1.5, 2 in equal volumes, 25 deg,
// h = 25) with the calibration's values written out, as case-file text for the solver and study
// tests. The two pair masses that involve the large species, its density (relative to the
// small's) and extra sections (e.g. a solver: line) are replaceable.
#pragma once

#include <string>

namespace segrheo::testing {

inline std::string ternary_case_text(double m_large_small = 10.88, double m_large_medium = 2.876,
                                     double large_density = 1.0, const std::string& extra = "") {
  return R"(
mixture:
  species:
    - {name: small, diameter: 1}
    - {name: medium, diameter: 1.5}
    - {name: large, diameter: 2, density: )" +
         std::to_string(large_density) + R"(}
  fractions: [0.333333333333333, 0.333333333333333, 0.333333333333334]
flow: {inclination_deg: 25, height: 25}
segregation:
  model: force_based
  alpha: quadratic
  drag_coefficient: 3.074
  pairs:
    - {intruder: medium, bed: small, neutral_mass: 4.454, k: 1.5}
    - {intruder: large, bed: small, neutral_mass: )" +
         std::to_string(m_large_small) + R"(, k: 2, drag_coefficient: 2.765}
    - {intruder: large, bed: medium, neutral_mass: )" +
         std::to_string(m_large_medium) + R"(, k: 1.5}
diffusion: {b: 0.0466}
rheology: {mu_s: 0.3715, mu_2: 0.9214, I_0: 0.8466, phi_max: 0.5889, phi_slope: 0.1556}
)" + extra;
}

// The same mixture with the multi-component Gray & Thornton flux (Gray & Ancey 2011): one speed
// per pair (S_ij in sqrt(g d_S)) and a constant D = 0.05 d_S sqrt(g d_S); no solver section.
inline constexpr const char* kGrayThorntonTernaryCaseText = R"(
mixture:
  species:
    - {name: small, diameter: 1}
    - {name: medium, diameter: 1.5}
    - {name: large, diameter: 2}
  fractions: [0.333333333333333, 0.333333333333333, 0.333333333333334]
flow: {inclination_deg: 25, height: 25}
segregation:
  model: gray_thornton
  pairs:
    - {intruder: medium, bed: small, segregation_speed: 0.01}
    - {intruder: large, bed: small, segregation_speed: 0.025}
    - {intruder: large, bed: medium, segregation_speed: 0.012}
diffusion: {model: constant, diffusivity: 0.05}
rheology: {mu_s: 0.3715, mu_2: 0.9214, I_0: 0.8466, phi_max: 0.5889, phi_slope: 0.1556}
)";

}  // namespace segrheo::testing
