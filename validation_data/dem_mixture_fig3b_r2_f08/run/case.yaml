# DEM reference of the paper's Fig. 3(b) scene: a mixture of r = 2.0, f_T = 0.8 (by volume) flowing
# at 25 deg, 25 d_S deep at rest (Tripathi et al., PRE 103, L031301 (2021)), in a 10 x 10 d_S
# periodic box instead of the paper's 20 x 20 (README.md gives the grain count; it says why and how the
# box was checked). Starts well mixed (every grain at a random place in a loose column) and is
# recorded from the start in windows of 20 time units, so the centres of mass of the species give
# the transient and blocks of five windows (100 time units) the steady profiles' standard errors.
# Run:   segrheo calibrate validation_data/dem_mixture_fig3b_r2_f08/case.yaml --threads 1
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "DEM reference, r = 2.0, f_T = 0.8, 25 deg (Fig. 3(b)), 10 x 10 box, well mixed"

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
  size_ratio: 2.0        # [paper]
  large_fraction: 0.8    # f_T [paper]
  inclination_deg: 25    # [paper]
  start: well_mixed
  start_time: 10         # the fall from the loose column
  window_time: 20        # one averaged profile per 20 time units
  windows: 250           # 5,010 time units in all [assumed: the composition's time constant is ~1,000]

measure:
  profile_bin: 0.5       # [docs: bins of 0.5 d_S]
  profile_interval: 0.5

output:
  directory: out/dem_mixture_fig3b_r2_f08
