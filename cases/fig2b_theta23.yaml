# Fig. 2(b) of Tripathi, Kumar, Nema & Khakhar, PRE 103, L031301 (2021), theta = 23 deg:
# a 50/50 mixture of grains of size ratio 1.5 on a 23 deg chute, quadratic alpha(f) with k = 1.5
# and the same m_N as at 25 deg (alpha0 assumed independent of theta, after van der Vaart et al.).
# Expect the same segregated shape as at 25 deg (f_0L ~ 0.02, large grains at the surface) and
# a much slower flow: tan(23 deg) = 0.42 lies just above mu_s = 0.382, so I and u are small
# (surface speed about 3 sqrt(g d_S) with the fallback rheology, against about 7 at 25 deg).
# The velocity profile of this scene is also the theta = 23 deg curve of Fig. 4(a).
# Run:   segrheo run cases/fig2b_theta23.yaml        (writes out/fig2b_theta23/)
# Plot:  gnuplot plot.gp in the output directory (done for you when gnuplot is installed).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
# m_N, c and b come from the project's own DEM intruder runs, mu(I) and phi(I) from its DEM
# rheology sweep (validation_data/); k is the paper's. cases/fig2b_theta23_literature.yaml has the
# paper's and the literature's values instead.
description: "Fig. 2(b), quadratic alpha, r = 1.5, f_T = 0.5, theta = 23 deg, DEM-calibrated inputs"

mixture:
  size_ratio: 1.5        # r = d_L/d_S, dimensionless [paper]
  large_fraction: 0.5    # f_T = (1/h) int f_L dy, dimensionless [paper, Fig. 2]

flow:
  inclination_deg: 23    # theta in degrees [paper, Fig. 2(b)]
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
  directory: ../out/fig2b_theta23
  plot: true
