# cases/fig2b_theta23.yaml's scene with the gray_thornton flux model, written by scripts/validation_report.py
mixture:
  size_ratio: 1.5
  large_fraction: 0.5
flow:
  inclination_deg: 23
  height: 25
  base_slip: 0
segregation:
  model: gray_thornton
  segregation_speed: 0.02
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
