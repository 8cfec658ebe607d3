mixture: {size_ratio: 1.5, large_fraction: 0.5}
flow: {inclination_deg: 25, height: 25}
segregation: {neutral_mass: 4.85, alpha: quadratic, k: 1.5, drag_coefficient: 3.0}
diffusion: {b: 0.042}
rheology: {mu_s: 0.382, mu_2: 0.643, I_0: 0.279, phi_max: 0.6, phi_slope: 0.31}
solver:
  method: transient
  cells: 4
  grid: clustered
  stretching: 2.5
  scheme: central
  momentum: inertial
  rtol: 1e-6
  atol: 1e-9
  t_end: 10
  steady_tolerance: 1e-8
  regularization: 1e-3
  max_steps: 1000000000
initial: {composition: small_near_base, velocity: steady}
output: {directory: out/t, plot: false, times: [0, 1.5, 10, 1e300, 5]}
