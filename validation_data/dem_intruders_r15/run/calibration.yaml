# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/dem_intruders_r15/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
provides:
  segregation:
    neutral_mass: 4.454125297
    drag_coefficient: 3.074105729
  diffusion:
    b: 0.04664311225
results:
  neutral_mass: 4.454125297          # m_N, m_S
  neutral_mass_ci95: [3.754956815, 5.150928949]
  drag_coefficient: 3.074105729      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.359496922, 4.409626978]
  force_ratio: 1.319740829           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5646847527      # at the tether height
  inertial_number: 0.1697442099
  shear_rate: 0.3911949153            # sqrt(g/d_S)
  viscosity: 12.07486452             # eta = tau / gammadot
  friction: 0.4656693202              # mu = tau / P
  b: 0.04664311225                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.001315339155
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 0.4179934422
    slope: -0.09384411401
    chi2: 0.2295792547
    dof: 3
    weighted: true
  kinetic_energy_per_cycle: [14.03608984, 14.11417358, 14.35389692, 14.24902455, 14.22864448, 14.40731353, 14.19026455, 14.46240188, 14.48232065, 14.34590934, 14.18637832, 14.23094468, 14.56455995, 14.36532821, 14.24945604, 14.34057567, 14.19256294, 14.0760463, 14.06585255, 14.40183799, 14.15909749, 14.35805425]  # per grain at each release, m_S g d_S
  kinetic_energy_drift: 0.0229383268  # (last - first) / first: a steady flow keeps it near 0
conditions:
  size_ratio: 1.5
  inclination_deg: 25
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
  wall_time_s: 0.057311148   # of the last process (a resumed run: its part)
