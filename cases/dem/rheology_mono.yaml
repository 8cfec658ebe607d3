# DEM calibration of the mixture rheology's monodisperse limit: mu(I) = mu_s + (mu_2 - mu_s) /
# (1 + I_0/I) and phi = phi_max - a I (Jop et al., Nature 441, 727 (2006); da Cruz et al., PRE 72,
# 021309 (2005)) from steady chute flows of the small grains at several inclines (docs/theory.md,
# "Parameters and what the calibration delivers"). In steady chute flow mu = tan(theta) through the
# bulk, so each incline gives one mu and a band of I; together they give the law. The layer is run
# steepest first.
# Run:   segrheo calibrate cases/dem/rheology_mono.yaml        (writes out/dem_rheology_mono/)
# Use:   rheology: {calibration: ../out/dem_rheology_mono/calibration.yaml} in a continuum case.
# Units: length d_S, mass m_S, force m_S g (time sqrt(d_S/g)).
description: "mu(I), phi(I) of the small grains from five inclines"

dem:
  box_length: 10         # d_S: the rheology needs no intruders, a smaller box averages enough
  box_width: 10
  depth: 20              # at rest [paper: the intruder layer]
  seed: 2

contact:
  stiffness: 2.0e5       # [lit: Silbert et al. 2001]
  friction: 0.5          # [paper]
  restitution: 0.88      # [paper]
  time_step: 1.0e-4

rheology:
  inclinations_deg: [29, 27, 25, 23, 22]  # the paper's 23-29 deg range and one slower flow
  start_time: 10
  settle_time: 100       # minimum per incline; then until the kinetic energy is steady
  average_time: 100
  exclude_base: 2        # d_S: the base layer is not bulk rheology
  exclude_surface: 3     # d_S below the surface (phi falls, I is ill-defined)

measure:
  profile_bin: 1
  profile_interval: 0.5

output:
  directory: ../../out/dem_rheology_mono
