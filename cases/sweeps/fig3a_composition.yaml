# The paper's Fig. 3(a) as a sweep: the steady profile of a size ratio 1.5 mixture on a 25 deg
# chute at nine compositions f_T = 0.1 ... 0.9 (the paper's curves are f_T = 0.2, 0.5, 0.8: points
# p0001, p0004, p0007), Eq. 7 with quadratic alpha and the same k = 1.5 at every f_T, as the paper
# takes it. Inputs as cases/fig2a_quadratic.yaml (DEM-calibrated m_N, c, b, mu(I)).
# Run:   segrheo sweep cases/sweeps/fig3a_composition.yaml --jobs 2
#        (writes out/fig3a_composition_sweep/: sweep.csv, points/pNNNN/, sweep_*.png)
# Expect f_0L to grow with f_T and the large grains' centre of mass to fall towards h/2 as they
# fill the layer; each point's mean_f_L equals its f_T (mass balance).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
description: "Fig. 3(a) as a sweep over f_T, r = 1.5, theta = 25 deg, DEM-calibrated inputs"

mixture:
  size_ratio: 1.5        # r = d_L/d_S [paper]
  large_fraction: 0.5    # f_T [paper, Fig. 2]; the sweep below sets it point by point

flow:
  inclination_deg: 25    # theta [paper, Fig. 2(a)]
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
  directory: ../../out/fig3a_composition
  plot: true

sweep:
  over:
    mixture.large_fraction: "0.1:0.9:9"   # nine evenly spaced f_T, ends included
