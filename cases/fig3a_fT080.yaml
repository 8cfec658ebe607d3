# Fig. 3(a) of Tripathi, Kumar, Nema & Khakhar, PRE 103, L031301 (2021), f_T = 0.8:
# a binary mixture of size ratio 1.5 with 80% large grains by volume on a 25 deg chute,
# quadratic alpha(f) with the same k = 1.5 as for f_T = 0.5 (that curve is fig2a_quadratic.yaml).
# Expect a large-rich mixture: the base keeps a sizeable share of large grains (f_0L ~ 0.25 with
# these fallback parameters) and f_L climbs to 1 at y = h; the flow is slower than at f_T = 0.5
# because d_mix is larger everywhere.
# The velocity profile of this scene is also the f_T = 0.8 curve of Fig. 4(b).
# Run:   segrheo run cases/fig3a_fT080.yaml        (writes out/fig3a_fT080/)
# Plot:  gnuplot plot.gp in the output directory (done for you when gnuplot is installed).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
# m_N, c and b come from the project's own DEM intruder runs, mu(I) and phi(I) from its DEM
# rheology sweep (validation_data/); k is the paper's. cases/fig3a_fT080_literature.yaml has the
# paper's and the literature's values instead.
description: "Fig. 3(a), quadratic alpha, r = 1.5, f_T = 0.8, theta = 25 deg, DEM-calibrated inputs"

mixture:
  size_ratio: 1.5        # r = d_L/d_S, dimensionless [paper]
  large_fraction: 0.8    # f_T = (1/h) int f_L dy, dimensionless [paper, Fig. 3(a)]

flow:
  inclination_deg: 25    # theta in degrees [paper, Fig. 3]
  height: 25             # h in d_S: layer depth at rest in the mixture runs [paper]; the
                         # flowing layer dilates by a few percent, which only rescales y
  base_slip: 0           # u(0) in sqrt(g d_S): no slip on the bumpy base [assumed]

segregation:
  model: force_based     # v_L = alpha(f) m_L g cos(theta) / (c pi eta d_L) [paper, Eq. 5]
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f) [paper, Eq. 7]
  k: 1.5                 # dimensionless [paper, fitted for r = 1.5]
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml
                         # m_N = 4.45 [3.75, 5.15] (95%), c: the DEM intruder protocol of the
                         # paper, 198 trajectories [DEM: segrheo calibrate, validation_data/]

diffusion:
  model: shear_scaled    # D = b d_mix^2 gammadot [paper; lit: Fan et al. 2015]
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml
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
  directory: ../out/fig3a_fT080
  plot: true
