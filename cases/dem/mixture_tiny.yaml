# A tiny bidisperse mixture for tests and a first look (seconds): r = 1.5, f_T = 0.5 in a 6 x 6 d_S
# chute 8 d_S deep, three short windows. Not a reference; cases/dem/mixture_fig2a.yaml is.
# Run:   segrheo calibrate cases/dem/mixture_tiny.yaml
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "tiny bidisperse mixture (test scene)"

dem:
  box_length: 6
  box_width: 6
  depth: 8
  seed: 3

mixture:
  size_ratio: 1.5
  large_fraction: 0.5
  inclination_deg: 27
  start_time: 1
  window_time: 0.5
  windows: 3

measure:
  profile_interval: 0.1
  msd_time: 0.4          # each species' displacement at the start of each window
  msd_fit_from: 0.1

output:
  directory: ../../out/dem_mixture_tiny
