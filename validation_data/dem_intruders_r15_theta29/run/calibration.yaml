# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/dem_intruders_r15_theta29/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
written_by: "segrheo 0.1.0 (commit 7b7350649343)"
provides:
  segregation:
    neutral_mass: 4.426620774
    drag_coefficient: 3.258310559
  diffusion:
    b: 0.04101250406
results:
  neutral_mass: 4.426620774          # m_N, m_S
  neutral_mass_ci95: [3.840602742, 4.981415351]
  drag_coefficient: 3.258310559      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.556984911, 4.489752565]
  force_ratio: 1.31159134           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5222171552      # at the tether height
  inertial_number: 0.4215454132
  shear_rate: 0.9893128637            # sqrt(g/d_S)
  viscosity: 5.897339674             # eta = tau / gammadot
  friction: 0.5546382865              # mu = tau / P
  b: 0.04101250406                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.001111701011
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 0.378224126
    slope: -0.08544308296
    chi2: 1.918849768
    dof: 3
    weighted: true
  kinetic_energy_per_cycle: [86.15623573, 91.40360323, 94.61108912, 97.57219243, 99.76818819, 101.212318, 102.447867, 103.5893035, 104.2347031, 105.2438621, 106.2306698, 106.7539015, 106.9947805, 107.4825528, 107.8790033, 108.0318228, 108.1246178, 108.2935842, 108.3285314, 107.7182129, 107.7855592, 107.087075]  # per grain at each release, m_S g d_S
  kinetic_energy_drift: 0.2429405027  # (last - first) / first: a steady flow keeps it near 0
conditions:
  size_ratio: 1.5
  inclination_deg: 29
  depth: 20                # at rest, d_S
  box: [20, 20]
  tether_height: 10.5
  masses: [1.5, 3, 4.5, 6, 7.5]
  intruders_per_cycle: 9
  cycles: 22
  trajectories: 198
  track_time: 50
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, damping: per_pair, time_step: 0.0001}
  seed: 1
  grains: 9114
  threads: 2
  wall_time_s: 7766.716225   # of the last process (a resumed run: its part)
