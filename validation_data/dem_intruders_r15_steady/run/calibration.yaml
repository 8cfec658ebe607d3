# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo calibrate validation_data/dem_intruders_r15_steady/case.yaml`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
written_by: "segrheo 0.1.0 (commit a152bfd37800)"
provides:
  segregation:
    neutral_mass: 4.588602183
    drag_coefficient: 2.74457406
  diffusion:
    b: 0.04644441466
results:
  neutral_mass: 4.588602183          # m_N, m_S
  neutral_mass_ci95: [3.789626263, 5.396681276]
  drag_coefficient: 2.74457406      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.037432186, 4.203506162]
  force_ratio: 1.359585832           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5647039218      # at the tether height
  inertial_number: 0.1687294849
  shear_rate: 0.3882925969            # sqrt(g/d_S)
  viscosity: 12.15961761             # eta = tau / gammadot
  friction: 0.4668113324              # mu = tau / P
  b: 0.04644441466                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.000798469418
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 0.4823155811
    slope: -0.1051116575
    chi2: 4.667662716
    dof: 3
    weighted: true
  kinetic_energy_per_cycle: [13.46224959, 13.84876843, 13.93832549, 14.21859247, 14.14891862, 14.07380012, 13.97640244, 14.1233512, 13.92236741, 14.04766071, 14.04466382, 13.61423294, 13.79189019, 14.01548053, 14.06819869, 14.04330578, 13.93317616, 13.59835447, 13.68024989, 14.01152906, 14.11823735, 14.12192478, 14.04302247, 13.97961896, 13.95980317, 13.93956487, 14.05167786, 14.13381721, 14.24244711, 14.01887443, 13.98560193, 14.1062938, 14.08727774, 13.8921791, 13.87003078, 13.99177193, 13.50956917, 13.71261857, 13.77066367, 13.86125312, 13.85809176, 14.06370506, 14.11403748, 14.00100853, 13.76659367, 14.18012585, 13.97316249, 14.29608237, 14.28525845, 14.19887678, 14.00335633, 14.17135139, 13.9507861, 13.78193401, 13.88583795, 14.07547316]  # per grain at each release, m_S g d_S
  kinetic_energy_drift: 0.04555134446  # (last - first) / first: a steady flow keeps it near 0
conditions:
  size_ratio: 1.5
  inclination_deg: 25
  depth: 20                # at rest, d_S
  box: [20, 20]
  tether_height: 10.5
  masses: [1.5, 3, 4.5, 6, 7.5]
  intruders_per_cycle: 9
  cycles: 56
  trajectories: 504
  track_time: 50
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, damping: per_pair, time_step: 0.0001}
  seed: 1
  grains: 9114
  threads: 2
  wall_time_s: 17270.81091   # of the last process (a resumed run: its part)
