mixture: {size_ratio: 0x10, large_fraction: 0o7}
flow: {inclination_deg: 25, height: 25}
segregation: {neutral_mass: 4.85, alpha: quadratic, k: 1.5, drag_coefficient: 3.0}
diffusion: {b: 0.042}
rheology: {mu_s: 0.382, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, phi_slope: 0.31}
solver: {points: 0x7fffffffffffffff}
