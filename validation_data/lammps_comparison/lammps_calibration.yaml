# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,
# PRE 103, L031301 (2021), run by `segrheo dem analyse-lammps validation_data/lammps_comparison/case.yaml WORK/lammps`.
# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.
# A continuum case uses it with `calibration: <this file>` in its segregation and
# diffusion sections, which then take the values under `provides`.
provides:
  segregation:
    neutral_mass: 10.46352989
    drag_coefficient: 3.076774079
  diffusion:
    b: 0.04496879976
results:
  neutral_mass: 10.46352989          # m_N, m_S
  neutral_mass_ci95: [7.538892024, 13.1081003]
  drag_coefficient: 3.076774079      # c of F_drag = c pi eta d_L v_L
  drag_coefficient_ci95: [2.159954729, 5.34591231]
  force_ratio: 1.307941236           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density
  packing_fraction: 0.5661169371      # at the tether height
  inertial_number: 0.1658808727
  shear_rate: 0.3034317108            # sqrt(g/d_S)
  viscosity: 9.844430397             # eta = tau / gammadot
  friction: 0.4674062658              # mu = tau / P
  b: 0.04496879976                     # D = b d_S^2 gammadot (small grains)
  b_standard_error: 0.002891434432
  fit:                  # x = eta d_L v_L = intercept + slope m_L
    intercept: 0.9810890984
    slope: -0.09376272716
    chi2: 3.508273103e-31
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
  wall_time_s: 621   # of the last process (a resumed run: its part)
