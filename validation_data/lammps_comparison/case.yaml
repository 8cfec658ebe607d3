# The engine against LAMMPS (issue 4 item 5): one scene run by `segrheo calibrate` and by
# `segrheo dem export-lammps` + `lmp -in in.segrheo` + `segrheo dem analyse-lammps`, compared on
# phi(y), u(y) and the intruders' rise velocity (compare_physics.sh in this directory; README.md
# has the numbers). A moderate scene for a 25-minute budget on one core: two intruders of r = 2
# in a 10 x 10 d_S chute 12 d_S deep at rest, ten cycles of a 20-time-unit track.
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "engine vs LAMMPS: 2 intruders r = 2, 10 x 10 x 12, 25 deg"

dem:
  box_length: 10
  box_width: 10
  depth: 12
  seed: 5
  threads: 1

contact:
  stiffness: 2.0e5
  friction: 0.5
  restitution: 0.88
  damping: per_pair      # LAMMPS: granular hooke + tsuji damping fitted to e_n = 0.88 per pair
  time_step: 1.0e-4

intruders:
  count: 2
  size_ratio: 2
  masses: [4, 16]        # m_S; the same-density mass is 8
  tether_height: 6       # mid-depth
  tether_stiffness: 10
  repulsion_range: 4     # below half the box (the LAMMPS table acts between all images)
  repulsion_stiffness: 2

protocol:
  start_inclination_deg: 30
  start_time: 5
  inclination_deg: 25
  start_hold_time: 60
  hold_time: 5           # LAMMPS holds exactly this; the engine until the kinetic energy is steady
  ke_window: 1
  ke_sample_interval: 0.1
  ke_tolerance: 0.05
  track_time: 20
  sample_interval: 0.5
  cycles: 10

measure:
  profile_bin: 1
  profile_interval: 0.5
  msd_band: 1.5
  msd_grains: 200
  msd_time: 4
  msd_interval: 0.05
  msd_fit_from: 0.5

output:
  directory: out/lammps_comparison_engine
  snapshot_interval: 0
