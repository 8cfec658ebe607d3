# Fig. 3(b) of Tripathi, Kumar, Nema & Khakhar, PRE 103, L031301 (2021), f_T = 0.2:
# a binary mixture of size ratio 2 with 20% large grains by volume on a
# 25 deg chute, quadratic alpha(f) with the paper's k = 2 (m_N, c, b from the DEM intruder calibration below).
# Expect strong segregation: a base practically free of large grains (f_0L below 1e-6 with these
# fallback parameters) and a large-rich top layer; f_L reaches 1 at y = h.
# Run:   segrheo run cases/fig3b_fT020.yaml        (writes out/fig3b_fT020/)
# Plot:  gnuplot plot.gp in the output directory (done for you when gnuplot is installed).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
# m_N, c and b come from the project's own DEM intruder runs, mu(I) and phi(I) from its DEM
# rheology sweep (validation_data/); k is the paper's. cases/fig3b_fT020_literature.yaml has the
# paper's and the literature's values instead.
description: "Fig. 3(b), quadratic alpha, r = 2, f_T = 0.2, theta = 25 deg, DEM-calibrated inputs"

mixture:
  size_ratio: 2          # r = d_L/d_S, dimensionless [paper, Fig. 3(b)]
  large_fraction: 0.2    # f_T = (1/h) int f_L dy, dimensionless [paper, Fig. 3(b)]

flow:
  inclination_deg: 25    # theta in degrees [paper, Fig. 3]
  height: 25             # h in d_S: layer depth at rest in the mixture runs [paper]; the
                         # flowing layer dilates by a few percent, which only rescales y
  base_slip: 0           # u(0) in sqrt(g d_S): no slip on the bumpy base [assumed]

segregation:
  model: force_based     # v_L = alpha(f) m_L g cos(theta) / (c pi eta d_L) [paper, Eq. 5]
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f) [paper, Eq. 7]
  k: 2                   # dimensionless [paper, fitted for r = 2]
  calibration: ../validation_data/dem_intruders_r2_steady/run/calibration.yaml
                         # m_N = 10.88 [9.81, 11.88] (95%), c: the DEM intruder protocol of the
                         # paper, 96 trajectories in steady flow [DEM: segrheo calibrate, validation_data/]

diffusion:
  model: shear_scaled    # D = b d_mix^2 gammadot [paper; lit: Fan et al. 2015]
  calibration: ../validation_data/dem_intruders_r2_steady/run/calibration.yaml
                         # b of the small grains at the tether height [DEM]

rheology:
  model: mu_I            # mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I), phi = phi_max - a I
                         # [lit: Jop et al. 2006; da Cruz et al. 2005]
  mean_diameter: volume  # d_mix in I: volume-weighted
                         # [assumed; Tripathi & Khakhar 2011 not confirmed]
  calibration: ../validation_data/dem_rheology_mono/run/calibration.yaml
                         # mu(I), phi(I) of monodisperse small grains at five
                         # inclines [DEM: segrheo calibrate, validation_data/]

solver:
  method: closed_form    # Eq. 7 and its constant/linear-alpha analogues
  points: 201            # output points on [0, h]

output:
  directory: ../out/fig3b_fT020
  plot: true
