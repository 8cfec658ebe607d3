# An inclination scan over the flowing range: the steady profile of the Fig. 2(a) mixture (r = 1.5,
# f_T = 0.5, quadratic alpha, k = 1.5) from 21 to 29 deg in steps of 0.5 deg. A steady flow needs
# mu_s < tan(theta) < mu_2: with the DEM rheology (mu_s = 0.371, i.e. 20.4 deg) the layer stops
# below about 20.4 deg; the rheology was measured at 23 to 29 deg, so the points below 23 deg
# extrapolate it. Inputs as cases/fig2a_quadratic.yaml (DEM-calibrated m_N, c, b, mu(I)).
# Run:   segrheo sweep cases/sweeps/inclination_scan.yaml --jobs 2
#        (writes out/inclination_scan_sweep/: sweep.csv, points/pNNNN/, sweep_*.png)
# Expect I and the surface velocity to rise steeply with theta, and segregation to weaken (A is
# proportional to cot(theta), Eq. 7): f_0L grows with theta.
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
description: "Inclination scan 21-29 deg, r = 1.5, f_T = 0.5, DEM-calibrated inputs"

mixture:
  size_ratio: 1.5        # r = d_L/d_S [paper]
  large_fraction: 0.5    # f_T [paper, Fig. 2]

flow:
  inclination_deg: 25    # theta in degrees; the sweep below sets it point by point
  height: 25             # h in d_S: layer depth at rest in the mixture runs [paper]; the flowing
                         # layer dilates by a few percent, which only rescales y
  base_slip: 0           # u(0) in sqrt(g d_S): no slip on the bumpy base [assumed]

segregation:
  model: force_based
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f) [paper, Eq. 7]
  k: 1.5                 # [paper, fitted for r = 1.5]
  calibration: ../../validation_data/dem_intruders_r15/run/calibration.yaml
                         # m_N = 4.45 [3.75, 5.15] (95%), c: the DEM intruder protocol of the
                         # paper, 198 trajectories [DEM: segrheo calibrate, validation_data/]

diffusion:
  model: shear_scaled
  calibration: ../../validation_data/dem_intruders_r15/run/calibration.yaml
                         # b of the small grains at the tether height [DEM]

rheology:
  model: mu_I
  mean_diameter: volume  # d_mix in I: volume-weighted
                         # [assumed; Tripathi & Khakhar 2011 not confirmed]
  calibration: ../../validation_data/dem_rheology_mono/run/calibration.yaml
                         # mu(I), phi(I) of monodisperse small grains at five
                         # inclines [DEM: segrheo calibrate, validation_data/]

solver:
  method: closed_form
  points: 201            # output points on [0, h]

output:
  directory: ../../out/inclination_scan
  plot: true

sweep:
  over:
    flow.inclination_deg: "21:29:17"   # 21, 21.5, ..., 29 deg
