# The Fig. 2(a) mixture starting fully segregated the stable way round: small grains below
# y = (1 - f_T) h, large above. Diffusion mixes the interface until it balances segregation;
# the steady state is the same Eq. 7 profile as from a well-mixed start.
# Run:   segrheo run cases/transient_fig2a_small_near_base.yaml
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
description: "transient, Fig. 2(a) mixture from small-near-base layers"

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
  method: transient
  cells: 100
  scheme: sg_logmean
  momentum: quasi_steady
  steady_tolerance: 1.0e-8

initial:
  composition: small_near_base

output:
  directory: ../out/transient_fig2a_small_near_base
  plot: true
  times: [0, 10, 100, 1000, 10000]   # snapshots in sqrt(d_S/g), written to snapshots/
