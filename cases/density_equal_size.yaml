# Density alone: grains of one size (r = 1), the species "heavy" (L) twice as dense, 50/50,
# 25 deg, run from a well-mixed start to its steady state (docs/theory.md, "Density
# differences"). For r = 1 the neutral mass is the bed grain's own, m_N = 1, so alpha0 = 1/R - 1
# = -0.5: the heavy grains sink and fill the lower part, the interface steeper where the pressure
# (and with it eta) is small. The DEM reference of this scene: validation_data/dem_mixture_density_r1/.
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
  alpha: linear          # alpha = alpha0 (1 - f): the net weight (m_L - m_mix) g of a grain in a bed
                         # of the mixture's mean mass m_mix = f m_L + (1 - f) m_S [assumed]
  drag_coefficient: 3.07 # c of the r = 1.5 intruder calibration (validation_data/
                         # dem_intruders_r15/), carried over to r = 1 [assumed]

diffusion:
  model: shear_scaled
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml
                         # b of the small grains [DEM]

rheology:
  model: mu_I
  mean_diameter: volume
  calibration: ../validation_data/dem_rheology_mono/run/calibration.yaml
                         # mu(I), phi(I) of grains of one size [DEM]

solver:
  method: transient      # RODAS3 with the exact Jacobian (tridiagonal plus a rank-one upper part)
  cells: 100

output:
  directory: ../out/density_equal_size
  times: [50, 200, 1000]
  plot: true
