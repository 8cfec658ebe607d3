description: all keys, linear alpha, sauter diameter
mixture:
  size_ratio: !!float 2
  large_fraction: 0.25
flow:
  inclination_deg: 27.5
  height: 40
  base_slip: 0.1
segregation:
  model: force_based
  neutral_mass: 12
  alpha: linear
  k: 3            # ignored with linear alpha: a warning
  drag_coefficient: 2.5
diffusion:
  model: shear_scaled
  b: 0.05
rheology:
  model: mu_I
  mu_s: 0.38
  mu_2: 0.64
  I_0: 0.28
  phi_max: 0.6
  phi_slope: 0.3
  mean_diameter: sauter
solver:
  method: closed_form
  points: 2
output:
  directory: "out/all keys \u00e9\t"
  plot: false
