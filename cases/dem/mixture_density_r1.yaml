# A DEM mixture of one size and two densities: r = 1, R = rho_L/rho_S = 2, f_T = 0.5, at 25 deg in
# a 10 x 10 d_S periodic chute 25 d_S deep, from a well-mixed start; the reference for
# cases/density_equal_size.yaml (docs/theory.md, "Density differences"). Not run yet: at about
# 2,000 grains it takes roughly an hour per 4,000 time units on two threads.
# Run:   segrheo calibrate cases/dem/mixture_density_r1.yaml   (writes out/dem_mixture_density_r1/)
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "one size, R = 2 (heavy species L), f_T = 0.5, 25 deg, 10 x 10 box"

dem:
  box_length: 10
  box_width: 10
  depth: 25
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
  start_time: 10
  window_time: 20
  windows: 100

measure:
  profile_bin: 1
  profile_interval: 0.5

output:
  directory: ../../out/dem_mixture_density_r1
