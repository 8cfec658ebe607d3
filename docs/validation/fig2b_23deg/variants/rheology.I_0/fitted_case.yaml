# Resolved from cases/fig2b_theta23.yaml: every default filled in.
mixture:
  size_ratio: 1.5
  large_fraction: 0.5
flow:
  inclination_deg: 23
  height: 25
  base_slip: 0
segregation:
  model: force_based
  alpha: quadratic
  drag_coefficient: 3.074105729
  k: 1.5
  neutral_mass: 4.454125297
diffusion:
  model: shear_scaled
  b: 0.04664311225
rheology:
  model: mu_I
  mean_diameter: volume
  I_0: 0.8087019721012115
  mu_2: 0.9214125821
  mu_s: 0.3714751977
  phi_max: 0.5888872132
  phi_slope: 0.1555928739
solver:
  method: closed_form
  points: 201
output:
  directory: "../../../../../out/fig2b_theta23"
  plot: true
