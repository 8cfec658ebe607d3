# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/dem_intruders_r2/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
provides:
  segregation:
    neutral_mass: 11.14942947
    drag_coefficient: 2.341450539
  diffusion:
    b: 0.04819021463
results:
  neutral_mass: 11.14942947          # m_N, m_S
  neutral_mass_ci95: [9.754807443, 13.01843032]
  drag_coefficient: 2.341450539      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [1.810711845, 3.312329033]
  force_ratio: 1.393678683           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5655857442      # at the tether height
  inertial_number: 0.1663389238
  shear_rate: 0.3837177554            # sqrt(g/d_S)
  viscosity: 12.342668             # eta = tau / gammadot
  friction: 0.4659974592              # mu = tau / P
  b: 0.04819021463                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.002503857258
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 1.373705051
    slope: -0.1232085511
    chi2: 0.4284501187
    dof: 2
    weighted: true
  kinetic_energy_per_cycle: [11.10464172, 12.57099097, 13.32968718, 13.94251827, 14.18639063, 14.36333115, 13.95872035, 14.26250806, 14.42175794, 14.56105212, 14.31933161]  # per grain at each release, m_S g d_S
  kinetic_energy_drift: 0.2894906446  # (last - first) / first: a steady flow keeps it near 0
conditions:
  size_ratio: 2
  inclination_deg: 25
  depth: 20                # at rest, d_S
  box: [20, 20]
  tether_height: 10.5
  masses: [4, 8, 12, 16]
  intruders_per_cycle: 4
  cycles: 11
  trajectories: 44
  track_time: 50
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, damping: per_pair, time_step: 0.0001}
  seed: 1
  grains: 9132
  threads: 1
  wall_time_s: 0.0353036   # of the last process (a resumed run: its part)
