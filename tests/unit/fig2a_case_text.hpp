// The paper's Fig. 2(a) scene with its literature inputs, as case-file text (no solver: section),
// for the solver tests: r = 1.5, f_T = 0.5, 25 deg, h = 25, quadratic alpha with k = 1.5.
#pragma once

namespace segrheo::testing {

inline constexpr const char* kFig2aCaseText = R"(
mixture: {size_ratio: 1.5, large_fraction: 0.5}
flow: {inclination_deg: 25, height: 25}
segregation: {neutral_mass: 4.85, alpha: quadratic, k: 1.5, drag_coefficient: 3}
diffusion: {b: 0.042}
rheology: {mu_s: 0.382, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, phi_slope: 0.31}
)";

}  // namespace segrheo::testing
