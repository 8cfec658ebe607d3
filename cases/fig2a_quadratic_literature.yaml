# The literature-valued alternative of cases/fig2a_quadratic.yaml: m_N and k from the paper; c, b and the
# rheology from the literature; nothing from the project's own DEM calibration.
# Fig. 2(a) of Tripathi, Kumar, Nema & Khakhar, PRE 103, L031301 (2021), solid line:
# a 50/50 mixture of grains of size ratio 1.5 flowing down a 25 deg chute, quadratic alpha(f).
# Expect large grains near the surface (f_L -> 1 at y = h) and a small-rich base (f_0L ~ 0.02-0.1);
# the velocity profile is Bagnold-like, slowed towards the surface where d_mix grows.
# Run:   segrheo run cases/fig2a_quadratic_literature.yaml        (writes out/fig2a_quadratic_literature/)
# Plot:  gnuplot plot.gp in the output directory (done for you when gnuplot is installed).
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
description: "Fig. 2(a), quadratic alpha, r = 1.5, f_T = 0.5, theta = 25 deg, literature values"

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
  neutral_mass: 4.85     # m_N in m_S for r = 1.5 [paper]
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f) [paper, Eq. 7]
  k: 1.5                 # [paper, fitted for r = 1.5]
  drag_coefficient: 3.0  # c: Stokes value as literature fallback [to calibrate: DEM intruder fit]

diffusion:
  model: shear_scaled
  b: 0.042               # D = b d_mix^2 gammadot, b dimensionless
                         # [lit: Fan et al., PRL 115, 088001 (2015); to calibrate]

rheology:
  model: mu_I
  mu_s: 0.382            # [lit: Jop, Forterre & Pouliquen, Nature 441, 727 (2006), glass beads;
                         # to calibrate]
  mu_2: 0.643            # [lit: Jop et al. 2006; to calibrate]
  I_0: 0.279             # [lit: Jop et al. 2006; to calibrate]
  phi_max: 0.60          # [lit: da Cruz et al., PRE 72, 021309 (2005); to calibrate]
  phi_slope: 0.31        # a in phi = phi_max - a I [lit: da Cruz et al. 2005; to calibrate]
  mean_diameter: volume  # d_mix in I: volume-weighted
                         # [assumed; Tripathi & Khakhar 2011 not confirmed]

solver:
  method: closed_form
  points: 201            # output points on [0, h]

output:
  directory: ../out/fig2a_quadratic_literature
  plot: true
