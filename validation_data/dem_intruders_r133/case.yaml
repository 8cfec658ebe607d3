# DEM calibration of m_N and c for intruders of size ratio r = 4/3: the pair "2 d_S grains in a bed
# of 1.5 d_S grains" of the ternary case (cases/ternary_equal_volumes.yaml), whose alpha0 is
# interpolated there. With Hookean contacts stiff enough to be nearly rigid, an intruder of 4/3
# in a bed of 1 d_S grains stands for one of 2 in 1.5 (only the size ratio is dimensionless
# here; the stiffness in units of the bed grain's weight per diameter differs by 2.25, which the
# rigid limit does not feel [assumed]). The protocol and counts of
# ../dem_intruders_r15_steady/ (README.md): nine intruders, 56 cycles, 504 trajectories.
# Run:   scripts/dem_reference_runs.sh dem_intruders_r133   (resumes from run.incomplete/)
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "intruder protocol, r = 4/3, theta = 25 deg, 56 steady cycles"

dem:
  box_length: 20         # x, periodic, d_S [paper]
  box_width: 20          # z, periodic, d_S [paper]
  depth: 20              # layer depth at rest, d_S [paper, intruder runs]
  seed: 1
  threads: 1

contact:
  stiffness: 2.0e5       # k_n, m_S g / d_S [lit: Silbert et al. 2001]; k_t = 2/7 k_n
  friction: 0.5          # [paper]
  restitution: 0.88      # e_n of every pair [paper]
  damping: per_pair      # e_n = 0.88 for S-S, S-L and L-L (lammps: one gamma_n as LAMMPS)
  time_step: 1.0e-4      # about 50 steps a contact

intruders:
  count: 9               # [paper]
  size_ratio: 1.333333333333333   # d_L / d_S = 2 / 1.5, the ternary pair [assumed]
  masses: [1.2, 2.0, 2.8, 3.6, 4.4] # m_S; m_N ~ 2.9 (alpha0 ~ 0.21 interpolated) inside [assumed]
  tether_height: 10.5    # d_S above the base [paper]
  tether_stiffness: 10   # m_S g / d_S [assumed: "a small spring force"]
  repulsion_range: 4     # d_S [assumed]
  repulsion_stiffness: 2 # m_S g / d_S [assumed: "a small repulsive force"]

protocol:
  start_inclination_deg: 30  # [paper]
  start_time: 10             # [assumed: "a brief time period"]
  inclination_deg: 25        # [paper]
  start_hold_time: 400       # first hold: the flow from rest to steady. 100 was too short: in
                             # validation_data/dem_intruders_r2 the kinetic energy per grain
                             # still rose 11.1 -> 14.2 over the next 250 time units
  hold_time: 10              # later holds: intruders pulled back to the tether [assumed]
  ke_window: 5               # steady: two 5-time-unit means of the kinetic energy within 2%
  ke_tolerance: 0.02
  track_time: 50             # [paper]
  sample_interval: 0.5
  cycles: 56                 # 504 trajectories: a 95% interval of about +-10% on m_N (README.md)

measure:
  profile_bin: 1             # d_S
  profile_interval: 0.5
  msd_band: 1.5              # small grains within 1.5 d_S of the tether for b
  msd_grains: 200
  msd_time: 4
  msd_interval: 0.05

output:
  directory: ../../out/dem_intruders_r133
  snapshot_interval: 0       # e.g. 10 for a LAMMPS dump snapshot every 10 time units
