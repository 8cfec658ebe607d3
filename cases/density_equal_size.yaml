# Density alone: grains of one size (r = 1), the species "heavy" (L) twice as dense, 50/50,
# 25 deg, run from a well-mixed start to its steady state (docs/theory.md, "Density
# differences"). For r = 1 the neutral mass is the bed grain's own, m_N = 1, so alpha0 = 1/R - 1
# = -0.5: the heavy grains sink and fill the lower half; f_L falls from 0.68 at y = 11 to 1e-3 at
# y = 21, steeper where the pressure (and with it eta) is small.
# Run:   segrheo run cases/density_equal_size.yaml      (writes out/density_equal_size/)
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)); R = rho_L / rho_S.
description: "r = 1, R = 2 (heavy species L), f_T = 0.5, theta = 25 deg, transient from well mixed"

mixture:                 # the species form: names, diameters and densities in any units (the
  species:               # smaller diameter is d_S; of equal ones the first listed is S)
    - {name: light, diameter: 1, density: 1}
    - {name: heavy, diameter: 1, density: 2}   # R = rho_L/rho_S = 2 [assumed]
  fractions: [0.5, 0.5]  # depth-averaged volume fractions, summing to 1

flow:
  inclination_deg: 25
  height: 25
  base_slip: 0

segregation:
  model: force_based
  neutral_mass: 1        # m_N for r = 1: an intruder like the bed grains is neutral [exact]
  alpha: quadratic       # [assumed: the size-segregation form, k = 1.5 as for r = 1.5]
  k: 1.5
  drag_coefficient: 3    # c [assumed: Stokes]

diffusion:
  model: shear_scaled
  b: 0.042               # [lit: Fan et al. 2015]

rheology:
  model: mu_I
  mean_diameter: volume
  mu_s: 0.382            # [lit: Jop et al. 2006]
  mu_2: 0.643
  I_0: 0.279
  phi_max: 0.6           # [assumed]
  phi_slope: 0.31        # [assumed]

solver:
  method: transient      # RODAS3 with the exact Jacobian (tridiagonal plus a rank-one upper part)
  cells: 100

output:
  directory: ../out/density_equal_size
  times: [50, 200, 1000]
  plot: true
