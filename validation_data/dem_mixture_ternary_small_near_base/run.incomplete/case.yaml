# DEM reference for the ternary continuum case from a layered start (small_near_base): sizes 1, 1.5
# and 2 d_S of one density in equal volumes, flowing at 25 deg, 25 d_S deep at rest, in a 10 x 10
# d_S periodic box (about 1,360 grains: 955 small, 283 medium, 119 large); the contact law
# and records of the Fig. 2(a) reference (../dem_mixture_fig2a/), a third species added; the
# start is the layered one the group's multicomponent paper (arXiv 2606.01327) also runs. Not a
# scene of the paper: the check of the N-species construction of docs/theory.md ("Mixtures of N
# species"), species by species.
# Run:   scripts/dem_reference_runs.sh dem_mixture_ternary_small_near_base   (resumes from run.incomplete/)
# About 1,360 grains x 5e7 steps: about 1 h on two threads (estimated from the Fig. 2(a) run's
# 1 h 7 min for 1,856 grains), 2 h on one.
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "DEM reference, ternary 1 : 1.5 : 2 d_S in equal volumes, 25 deg, 10 x 10 box, small near base"

dem:
  box_length: 10         # [assumed: as the Fig. 2(a) reference]
  box_width: 10
  depth: 25              # at rest [paper, mixture runs]
  seed: 1

contact:
  stiffness: 2.0e5       # [lit: Silbert et al. 2001]
  friction: 0.5          # [paper]
  restitution: 0.88      # [paper]
  time_step: 1.0e-4

mixture:
  species:               # the names of cases/ternary_equal_volumes.yaml, compared by name
    - {name: small, diameter: 1}
    - {name: medium, diameter: 1.5}
    - {name: large, diameter: 2}
  fractions: [0.333333333333333, 0.333333333333333, 0.333333333333334]
  inclination_deg: 25
  start: small_near_base  # the species stacked by size, the smallest at the base
  start_time: 10
  window_time: 20
  windows: 250           # 5,010 time units, as the binary references

measure:
  profile_bin: 0.5
  profile_interval: 0.5

output:
  directory: out/dem_mixture_ternary_small_near_base
