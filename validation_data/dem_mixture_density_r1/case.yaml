# DEM reference of density segregation: grains of one size (r = 1), species L twice as dense
# (R = rho_L/rho_S = 2), f_T = 0.5 by volume, flowing at 25 deg, 25 d_S deep at rest, in a 10 x 10
# d_S periodic box; the reference of cases/density_equal_size.yaml (docs/theory.md, "Density
# differences"). Starts well mixed (every grain at a random place in a loose column) and is recorded
# from the start in windows of 20 time units (blocks of five windows give the steady profiles'
# standard errors). The continuum model (cases/density_equal_size.yaml) needs t = 6,500 for 98% of its
# approach to steady, so the run is 8,010 time units: 2,865 grains x 8e7 steps = 2.3e11
# particle-steps, about 2.2 h on two threads (2.9e7 particle-steps/s), 4.5 h on one.
# Run:   scripts/dem_reference_runs.sh dem_mixture_density_r1   (resumes from run.incomplete/)
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "DEM reference, r = 1, R = 2, f_T = 0.5, 25 deg, 10 x 10 box, well mixed"

dem:
  box_length: 10         # [assumed: as the project's other 10 x 10 references]
  box_width: 10
  depth: 25              # at rest [paper, mixture runs]
  seed: 1

contact:
  stiffness: 2.0e5       # [lit: Silbert et al. 2001]
  friction: 0.5          # [paper]
  restitution: 0.88      # [paper]
  time_step: 1.0e-4

mixture:
  size_ratio: 1
  large_fraction: 0.5
  density_ratio: 2       # each grain of species L has mass 2 m_S
  inclination_deg: 25
  start: well_mixed
  start_time: 10
  window_time: 20
  windows: 400           # 8,010 time units [the continuum's 98% at t = 6,500, with margin]

measure:
  profile_bin: 0.5
  profile_interval: 0.5
  msd_time: 4            # each species' displacement in y, for the mixture's own b
  msd_interval: 0.05
  msd_fit_from: 0.5

output:
  directory: out/dem_mixture_density_r1
