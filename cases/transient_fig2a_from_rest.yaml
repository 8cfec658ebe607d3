# The Fig. 2(a) mixture released from rest on the 25 deg chute with the inertial momentum
# balance rho du/dt = d tau/dy + rho g sin(theta): the layer accelerates at about
# g (sin(theta) - mu_s cos(theta)) = 0.076 g and the velocity reaches the steady mu(I)
# profile in a few hundred time units, while the composition evolves too. The static friction
# is regularised at zero shear rate (solver.regularization, docs/theory.md). t_end = 1000 asks
# only the flow question; for the steady composition, quasi_steady momentum is enough.
# Run:   segrheo run cases/transient_fig2a_from_rest.yaml
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
description: "transient, inertial start from rest, Fig. 2(a) mixture"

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
  momentum: inertial     # velocity is a differential unknown; starts from rest
  regularization: 1.0e-5 # gammadot_r of the static-friction term, sqrt(g/d_S)
  dilatancy: true        # phi = phi(I) per cell: the layer dilates as it accelerates
  rtol: 1.0e-6
  t_end: 1000            # sqrt(d_S/g): the flow question only

initial:
  composition: well_mixed
  velocity: rest

output:
  directory: ../out/transient_fig2a_from_rest
  plot: true
  times: [0, 10, 50, 100, 300, 1000]   # snapshots in sqrt(d_S/g), written to snapshots/
