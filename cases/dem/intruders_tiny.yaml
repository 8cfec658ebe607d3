# A tiny intruder calibration for tests and a first look (seconds, not hours): two intruders of
# r = 2 in an 8 x 8 d_S chute 7 d_S deep, two short cycles. Its numbers are not a calibration
# (the layer is too shallow and the tracks too short); cases/dem/intruders_r2.yaml is.
# Run:   segrheo calibrate cases/dem/intruders_tiny.yaml
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "tiny intruder protocol (test scene)"

dem:
  box_length: 8
  box_width: 8
  depth: 7
  seed: 11

contact:
  stiffness: 2.0e5
  friction: 0.5
  restitution: 0.88
  time_step: 1.0e-4

intruders:
  count: 2
  size_ratio: 2
  masses: [4, 16]
  tether_height: 3.5
  tether_stiffness: 50   # the shallow layer is barely fluid: hold harder than the default
  repulsion_range: 4

protocol:
  start_time: 1
  start_hold_time: 4
  hold_time: 1
  ke_window: 0.25
  ke_sample_interval: 0.05
  ke_tolerance: 0.5
  track_time: 1
  sample_interval: 0.1
  cycles: 2

measure:
  profile_interval: 0.25
  msd_time: 0.5
  msd_interval: 0.05
  msd_fit_from: 0.1

output:
  directory: ../../out/dem_intruders_tiny
  snapshot_interval: 1
