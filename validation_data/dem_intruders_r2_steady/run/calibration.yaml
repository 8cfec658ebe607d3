# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/dem_intruders_r2_steady/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
written_by: "segrheo 0.1.0 (commit e53ff66e9721-dirty)"
provides:
  segregation:
    neutral_mass: 10.88171818
    drag_coefficient: 2.76490543
  diffusion:
    b: 0.04630019403
results:
  neutral_mass: 10.88171818          # m_N, m_S
  neutral_mass_ci95: [9.806576069, 11.87595775]
  drag_coefficient: 2.76490543      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.269891582, 3.536038253]
  force_ratio: 1.360214772           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5658053393      # at the tether height
  inertial_number: 0.167498501
  shear_rate: 0.3862534572            # sqrt(g/d_S)
  viscosity: 12.18918111             # eta = tau / gammadot
  friction: 0.4635777916              # mu = tau / P
  b: 0.04630019403                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.001105044257
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 1.135384684
    slope: -0.1043387327
    chi2: 1.394691874
    dof: 2
    weighted: true
  kinetic_energy_per_cycle: [13.99194668, 14.04375974, 13.91888884, 13.98573171, 13.89296088, 14.11130645, 14.04178522, 13.94696523, 14.01451757, 13.99990029, 14.04394434, 14.16718361, 14.10881066, 14.14441861, 13.90536649, 13.99233271, 13.94606113, 13.92907537, 14.01563476, 13.95712007, 14.02178143, 13.92127315, 14.12946816, 13.99142763]  # per grain at each release, m_S g d_S
  kinetic_energy_drift: -3.709625605e-05  # (last - first) / first: a steady flow keeps it near 0
conditions:
  size_ratio: 2
  inclination_deg: 25
  depth: 20                # at rest, d_S
  box: [20, 20]
  tether_height: 10.5
  masses: [4, 8, 12, 16]
  intruders_per_cycle: 4
  cycles: 24
  trajectories: 96
  track_time: 50
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, damping: per_pair, time_step: 0.0001}
  seed: 1
  grains: 9132
  threads: 2
  wall_time_s: 8938.329487   # of the last process (a resumed run: its part)
