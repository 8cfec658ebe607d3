# The literature-valued alternative of cases/fig3a_fT020.yaml: m_N and k from the paper; c, b and the
# rheology from the literature; nothing from the project's own DEM calibration.
# Fig. 3(a) of Tripathi, Kumar, Nema & Khakhar, PRE 103, L031301 (2021), f_T = 0.2:
# a binary mixture of size ratio 1.5 with 20% large grains by volume on a 25 deg chute,
# quadratic alpha(f) with the same k = 1.5 as for f_T = 0.5 (that curve is fig2a_quadratic.yaml).
# Expect a small-rich mixture: a base almost free of large grains (f_0L ~ 2e-4 with these fallback
# parameters), f_L rising steeply in the upper third to 1 at y = h (centre of mass of the large
# grains near y = 22 d_S).
# The velocity profile of this scene is also the f_T = 0.2 curve of Fig. 4(b).
# Run:   segrheo run cases/fig3a_fT020_literature.yaml        (writes out/fig3a_fT020_literature/)
# Plot:  gnuplot plot.gp in the output directory (done for you when gnuplot is installed).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
description: "Fig. 3(a), quadratic alpha, r = 1.5, f_T = 0.2, theta = 25 deg, literature values"

mixture:
  size_ratio: 1.5        # r = d_L/d_S, dimensionless [paper]
  large_fraction: 0.2    # f_T = (1/h) int f_L dy, dimensionless [paper, Fig. 3(a)]

flow:
  inclination_deg: 25    # theta in degrees [paper, Fig. 3]
  height: 25             # h in d_S: layer depth at rest in the mixture runs [paper]; the
                         # flowing layer dilates by a few percent, which only rescales y
  base_slip: 0           # u(0) in sqrt(g d_S): no slip on the bumpy base [assumed]

segregation:
  model: force_based     # v_L = alpha(f) m_L g cos(theta) / (c pi eta d_L) [paper, Eq. 5]
  neutral_mass: 4.85     # m_N in m_S [paper, Fig. 1(d) intercept for r = 1.5]
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f) [paper, Eq. 7]
  k: 1.5                 # dimensionless [paper, fitted for r = 1.5]
  drag_coefficient: 3.0  # c, dimensionless: Stokes value as literature fallback
                         # [to calibrate: DEM intruder fit, slope of Fig. 1(d)]

diffusion:
  model: shear_scaled    # D = b d_mix^2 gammadot [paper; lit: Fan et al. 2015]
  b: 0.042               # D = b d_mix^2 gammadot, b dimensionless
                         # [lit: Fan et al., PRL 115, 088001 (2015); to calibrate]

rheology:
  model: mu_I            # mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I), phi = phi_max - a I
                         # [lit: Jop et al. 2006; da Cruz et al. 2005]
  mu_s: 0.382            # dimensionless [lit: Jop, Forterre & Pouliquen, Nature 441,
                         # 727 (2006), glass beads; to calibrate]
  mu_2: 0.643            # dimensionless [lit: Jop et al. 2006; to calibrate]
  I_0: 0.279             # dimensionless [lit: Jop et al. 2006; to calibrate]
  phi_max: 0.60          # dimensionless [lit: da Cruz et al., PRE 72, 021309 (2005);
                         # to calibrate]
  phi_slope: 0.31        # a in phi = phi_max - a I, dimensionless
                         # [lit: da Cruz et al. 2005; to calibrate]
  mean_diameter: volume  # d_mix in I: volume-weighted
                         # [assumed; Tripathi & Khakhar 2011 not confirmed]

solver:
  method: closed_form    # Eq. 7 and its constant/linear-alpha analogues
  points: 201            # output points on [0, h]

output:
  directory: ../out/fig3a_fT020_literature
  plot: true
