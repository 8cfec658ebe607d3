# DEM reference of the paper's Fig. 3(a) scene (r = 1.5, f_T = 0.2 by volume, 25 deg, 25 d_S deep
# at rest; Tripathi et al., PRE 103, L031301 (2021)) from the other side of the steady state: the
# small grains in the lower part of the loose column and the large ones above them (start:
# small_near_base), so that the separation of the species' centres of mass comes down to its
# plateau while the well-mixed run of ../dem_mixture_fig3a_fT020/ climbs to it. Everything else,
# seed included, is that run's case; README.md says why (the steady profile bracketed from two
# starts).
# Run:   segrheo calibrate validation_data/dem_mixture_fig3a_fT020_presegregated/case.yaml --threads 2
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "DEM reference, r = 1.5, f_T = 0.2, 25 deg (Fig. 3(a)), 10 x 10 box, pre-segregated start"

dem:
  box_length: 10         # [assumed: 10 x 10 instead of the paper's 20 x 20, as the well-mixed run]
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
  large_fraction: 0.2    # f_T [paper]
  inclination_deg: 25    # [paper]
  start: small_near_base # [assumed: the segregated side of the steady state]
  start_time: 10         # the fall from the loose column
  window_time: 20        # one averaged profile per 20 time units
  windows: 250           # 5,010 time units, as the well-mixed run

measure:
  profile_bin: 0.5       # [docs: bins of 0.5 d_S]
  profile_interval: 0.5

output:
  directory: out/dem_mixture_fig3a_fT020_presegregated
