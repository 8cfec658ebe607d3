# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/lammps_comparison/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
provides:
  segregation:
    neutral_mass: 13.54561109
    drag_coefficient: 3.382052972
  diffusion:
    b: 0.05154739051
results:
  neutral_mass: 13.54561109          # m_N, m_S
  neutral_mass_ci95: [10.19185172, 20.52161161]
  drag_coefficient: 3.382052972      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.171788942, 7.639017104]
  force_ratio: 1.693201386           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5656732365      # at the tether height
  inertial_number: 0.1622885309
  shear_rate: 0.291828843            # sqrt(g/d_S)
  viscosity: 9.959903928             # eta = tau / gammadot
  friction: 0.4711405913              # mu = tau / P
  b: 0.05154739051                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.002135106785
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 1.155431054
    slope: -0.08529929333
    chi2: 7.902298524e-32
    dof: 0
    weighted: true
conditions:
  size_ratio: 2
  inclination_deg: 25
  depth: 12                # at rest, d_S
  box: [10, 10]
  tether_height: 6
  masses: [4, 16]
  intruders_per_cycle: 2
  cycles: 10
  trajectories: 20
  track_time: 20
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, damping: per_pair, time_step: 0.0001}
  seed: 5
  grains: 1357
  threads: 1
  wall_time_s: 214.5606621   # of the last process (a resumed run: its part)
