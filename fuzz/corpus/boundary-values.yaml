mixture: {size_ratio: 1, large_fraction: 4.9e-324}
flow: {inclination_deg: 89.99999999999999, height: 25}
segregation: {neutral_mass: 4.85, alpha: quadratic, k: 1.5, drag_coefficient: 3.0}
diffusion: {b: 0.042}
rheology: {mu_s: 0.382, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, phi_slope: 0.31}
solver: {points: 1000000}
