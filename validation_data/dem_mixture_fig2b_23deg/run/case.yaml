# DEM reference of the paper's Fig. 2(b) scene: a mixture of r = 1.5, f_T = 0.5 (by volume) flowing
# at 23 deg, 25 d_S deep at rest (Tripathi et al., PRE 103, L031301 (2021)), in a 10 x 10 d_S
# periodic box instead of the paper's 20 x 20 (README.md gives the grain count; it says why and how the
# box was checked). Starts well mixed (every grain at a random place in a loose column) and is
# recorded from the start in windows of 20 time units, so the centres of mass of the species give
# the transient and blocks of five windows (100 time units) the steady profiles' standard errors.
# Run:   segrheo calibrate validation_data/dem_mixture_fig2b_23deg/case.yaml --threads 1
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "DEM reference, r = 1.5, f_T = 0.5, 23 deg (Fig. 2(b)), 10 x 10 box, well mixed"

dem:
  box_length: 10         # [assumed: 10 x 10 instead of the paper's 20 x 20, see README.md]
  box_width: 10
  depth: 25              # at rest [paper, mixture runs]
  seed: 1

contact:
  stiffness: 2.0e5       # [lit: Silbert et al. 2001]
  friction: 0.5          # [paper]
  restitution: 0.88      # [paper]
  time_step: 1.0e-4

mixture:
  size_ratio: 1.5        # [paper]
  large_fraction: 0.5    # f_T [paper]
  inclination_deg: 23    # [paper]
  start: well_mixed
  start_time: 10         # the fall from the loose column
  window_time: 20        # one averaged profile per 20 time units
  windows: 500           # 10,010 time units [assumed: at 23 deg the flow is slower and the
                         # composition's time constant ~2,000, twice that at 25 deg]

measure:
  profile_bin: 0.5       # [docs: bins of 0.5 d_S]
  profile_interval: 0.5

output:
  directory: out/dem_mixture_fig2b_23deg
