# Fig. 2(a) of Tripathi, Kumar, Nema & Khakhar, PRE 103, L031301 (2021), solid line:
# a 50/50 mixture of grains of size ratio 1.5 flowing down a 25 deg chute, quadratic alpha(f).
# Expect large grains near the surface (f_L -> 1 at y = h) and a small-rich base (f_0L ~ 0.02-0.1);
# the velocity profile is Bagnold-like, slowed towards the surface where d_mix grows.
# Run:   segrheo run cases/fig2a_quadratic.yaml        (writes out/fig2a_quadratic/)
# Plot:  gnuplot plot.gp in the output directory (done for you when gnuplot is installed).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
# m_N, c and b come from the project's own DEM intruder runs, mu(I) and phi(I) from its DEM
# rheology sweep (validation_data/); k is the paper's. cases/fig2a_quadratic_literature.yaml has the
# paper's and the literature's values instead.
description: "Fig. 2(a), quadratic alpha, r = 1.5, f_T = 0.5, theta = 25 deg, DEM-calibrated inputs"

mixture:
  size_ratio: 1.5        # r = d_L/d_S [paper]
  large_fraction: 0.5    # f_T [paper, Fig. 2]

flow:
  inclination_deg: 25    # theta [paper, Fig. 2(a)]
  height: 25             # h in d_S: layer depth at rest in the mixture runs [paper]; the flowing
                         # layer dilates by a few percent, which only rescales y
  base_slip: 0           # u(0) in sqrt(g d_S): no slip on the bumpy base [assumed]

segregation:
  model: force_based
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f) [paper, Eq. 7]
  k: 1.5                 # [paper, fitted for r = 1.5]
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml
                         # m_N = 4.45 [3.75, 5.15] (95%), c: the DEM intruder protocol of the
                         # paper, 198 trajectories [DEM: segrheo calibrate, validation_data/]

diffusion:
  model: shear_scaled
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml
                         # b of the small grains at the tether height [DEM]

rheology:
  model: mu_I
  mean_diameter: volume  # d_mix in I: volume-weighted
                         # [assumed; Tripathi & Khakhar 2011 not confirmed]
  calibration: ../validation_data/dem_rheology_mono/run/calibration.yaml
                         # mu(I), phi(I) of monodisperse small grains at five
                         # inclines [DEM: segrheo calibrate, validation_data/]

solver:
  method: closed_form
  points: 201            # output points on [0, h]

output:
  directory: ../out/fig2a_quadratic
  plot: true
