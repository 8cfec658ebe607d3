# The DEM mixture behind the paper's Fig. 2(a): a 50/50 mixture of r = 1.5 in a 20 x 20 d_S
# periodic chute, 25 d_S deep at rest, at 25 deg (Tripathi et al., PRE 103, L031301 (2021)).
# It starts well mixed (lattice layers of small and of large grains in random order) and records
# f_L(y), phi(y), u(y) every window; the composition takes thousands of time units to reach its
# steady state (docs/theory.md, "DEM scene and protocol"), so this is a long run: stop it and
# --resume it.
# Run:   segrheo calibrate cases/dem/mixture_fig2a.yaml         (writes out/dem_mixture_fig2a/)
# Compare with: segrheo run cases/fig2a_quadratic.yaml (profile.csv has the same column names).
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "bidisperse mixture r = 1.5, f_T = 0.5, 25 deg (Fig. 2(a))"

dem:
  box_length: 20         # [paper]
  box_width: 20          # [paper]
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
  inclination_deg: 25    # [paper]
  start_time: 10
  window_time: 100       # one averaged profile per 100 time units
  windows: 40            # 4,000 time units [assumed: the composition's time scale]

measure:
  profile_bin: 1
  profile_interval: 0.5

output:
  directory: ../../out/dem_mixture_fig2a
