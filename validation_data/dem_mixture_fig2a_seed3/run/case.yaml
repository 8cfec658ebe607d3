# A third seed of the Fig. 2(a) DEM reference (10 x 10 d_S box, r = 1.5, f_T = 0.5, 25 deg, 25 d_S
# deep at rest, well mixed, 250 windows of 20 time units): with seeds 1 and 2 it gives three
# independent runs of one scene, whose scatter is the error bar of a single run's steady profile
# (the block standard errors of one run measure its time average only).
# About 1,900 grains x 5e7 steps: 1.1-1.3 h on two threads, 2.5 h on one.
# Run:   scripts/dem_reference_runs.sh dem_mixture_fig2a_seed3   (resumes from run.incomplete/)
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "DEM reference, r = 1.5, f_T = 0.5, 25 deg (Fig. 2(a)), 10 x 10 box, well mixed, seed 3"

dem:
  box_length: 10         # [assumed: 10 x 10 instead of the paper's 20 x 20, see README.md]
  box_width: 10
  depth: 25              # at rest [paper, mixture runs]
  seed: 3                # the reference has 1, ../dem_mixture_fig2a_seed2 has 2

contact:
  stiffness: 2.0e5       # [lit: Silbert et al. 2001]
  friction: 0.5          # [paper]
  restitution: 0.88      # [paper]
  time_step: 1.0e-4

mixture:
  size_ratio: 1.5        # [paper]
  large_fraction: 0.5    # f_T [paper]
  inclination_deg: 25    # [paper]
  start: well_mixed
  start_time: 10         # the fall from the loose column
  window_time: 20        # one averaged profile per 20 time units
  windows: 250           # 5,010 time units in all [assumed: the composition's time constant is ~1,000]

measure:
  profile_bin: 0.5       # [docs: bins of 0.5 d_S]
  profile_interval: 0.5

output:
  directory: out/dem_mixture_fig2a_seed3
