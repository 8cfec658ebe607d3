# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/dem_intruders_r15/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
provides:
  segregation:
    neutral_mass: 3.749856494
    drag_coefficient: 5.409232195
  diffusion:
    b: 0.04533235256
results:
  neutral_mass: 3.749856494          # m_N, m_S
  neutral_mass_ci95: [-6.105214172, 7.532168348]
  drag_coefficient: 5.409232195      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.775383523, 106.070652]
  force_ratio: 1.111068591           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5650830288      # at the tether height
  inertial_number: 0.1696992988
  shear_rate: 0.3898765927            # sqrt(g/d_S)
  viscosity: 12.02729984             # eta = tau / gammadot
  friction: 0.4651571427              # mu = tau / P
  b: 0.04533235256                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.001617594612
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 0.199988426
    slope: -0.05333228786
    chi2: 2.80092436
    dof: 3
    weighted: true
  kinetic_energy_per_cycle: [14.03608984, 14.11417358, 14.35389692, 14.24902455, 14.22864448, 14.40731353, 14.19026455]  # per grain at each release, m_S g d_S
  kinetic_energy_drift: 0.01098416424  # (last - first) / first: a steady flow keeps it near 0
conditions:
  size_ratio: 1.5
  inclination_deg: 25
  depth: 20                # at rest, d_S
  box: [20, 20]
  tether_height: 10.5
  masses: [1.5, 3, 4.5, 6, 7.5]
  intruders_per_cycle: 9
  cycles: 7
  trajectories: 63
  track_time: 50
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, damping: per_pair, time_step: 0.0001}
  seed: 1
  grains: 9114
  threads: 2
  wall_time_s: 0.040431071   # of the last process (a resumed run: its part)
