# Resolved from docs/validation/fig2b_23deg/percolation/case.yaml: every default filled in.
mixture:
  size_ratio: 1.5
  large_fraction: 0.5
flow:
  inclination_deg: 23
  height: 25
  base_slip: 0
segregation:
  model: percolation
  percolation_coefficient: 0.06140217810543186
diffusion:
  model: shear_scaled
  b: 0.042
rheology:
  model: mu_I
  mean_diameter: volume
  I_0: 0.8465561593
  mu_2: 0.9214125821
  mu_s: 0.3714751977
  phi_max: 0.5888872132
  phi_slope: 0.1555928739
solver:
  method: closed_form
  points: 201
output:
  directory: "../../../../../out"
  plot: true
