# Resolved from cases/ternary_gray_thornton.yaml: every default filled in.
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
  model: gray_thornton
  pairs:
    - {intruder: medium, bed: small, segregation_speed: 0.019174877171898023}
    - {intruder: large, bed: small, segregation_speed: 0.002683225444421068}
    - {intruder: large, bed: medium, segregation_speed: 0.017501607310866637}
diffusion:
  model: constant
  diffusivity: 0.05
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
  directory: "../../../../../out/ternary_gray_thornton"
  plot: true
