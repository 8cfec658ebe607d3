# Resolved from cases/ternary_equal_volumes.yaml: every default filled in.
mixture:
  species:
    - {name: small, diameter: 1, density: 1}
    - {name: medium, diameter: 1.5, density: 1}
    - {name: large, diameter: 2, density: 1}
  fractions: [0.333333333333333, 0.333333333333333, 0.333333333333334]
flow:
  inclination_deg: 25
  height: 25
  base_slip: 0
segregation:
  model: force_based
  alpha: quadratic
  drag_coefficient: 3.074
  pairs:
    - {intruder: medium, bed: small, neutral_mass: 5.111312092665089, k: 1.5}
    - {intruder: large, bed: small, neutral_mass: 9.52969050993225, k: 2, drag_coefficient: 2.765}
    - {intruder: large, bed: medium, neutral_mass: 2.9541785386527994, k: 1.5}
diffusion:
  model: shear_scaled
  b: 0.04664311225
rheology:
  model: mu_I
  mean_diameter: volume
  I_0: 0.8465561593
  mu_2: 0.9214125821
  mu_s: 0.3714751977
  phi_max: 0.5888872132
  phi_slope: 0.1555928739
solver:
  method: steady
  cells: 100
  grid: uniform
  scheme: sg_logmean
  extrapolation: none
output:
  directory: "../../../../../out/ternary_equal_volumes"
  plot: true
