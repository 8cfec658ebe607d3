mixture: {size_ratio: .nan, large_fraction: 0.5}
flow: {inclination_deg: 25, height: .inf}
segregation: {neutral_mass: 4.85, alpha: quadratic, k: 1.5, drag_coefficient: 3.0}
diffusion: {b: -.Inf}
rheology: {mu_s: .NaN, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, phi_slope: 0.31}
