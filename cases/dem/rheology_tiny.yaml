# A tiny rheology sweep for tests and a first look (seconds): a 6 x 6 d_S chute 8 d_S deep at four
# inclines, briefly. Its numbers are not a calibration; cases/dem/rheology_mono.yaml is.
# Run:   segrheo calibrate cases/dem/rheology_tiny.yaml
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "tiny rheology sweep (test scene)"

dem:
  box_length: 6
  box_width: 6
  depth: 8
  seed: 4

rheology:
  inclinations_deg: [30, 28, 26, 24]
  start_time: 1
  settle_time: 1.5
  average_time: 1
  ke_window: 0.5
  ke_sample_interval: 0.05
  ke_tolerance: 0.5
  exclude_base: 1.5
  exclude_surface: 2

measure:
  profile_interval: 0.1

output:
  directory: ../../out/dem_rheology_tiny
