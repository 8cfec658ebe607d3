# segrheo calibration: mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I) and phi = phi_max - a I
# (Jop et al. 2006; da Cruz et al. 2005) from DEM chute flows at several inclines, run by
# `segrheo calibrate validation_data/dem_rheology_mono/case.yaml`. Errors are standard errors of the fit.
# A continuum case uses it with `calibration: <this file>` in its rheology section.
provides:
  rheology:
    mu_s: 0.3714751977
    mu_2: 0.9214125821
    I_0: 0.8465561593
    phi_max: 0.5888872132
    phi_slope: 0.1555928739
results:
  mu_s: 0.3714751977
  mu_s_error: 0.006266420826
  mu_2: 0.9214125821
  mu_2_error: 0.1356698901
  I_0: 0.8465561593
  I_0_error: 0.3199408724
  mu_rms_residual: 0.008973825356
  phi_max: 0.5888872132
  phi_max_error: 0.0005988313344
  phi_slope: 0.1555928739
  phi_slope_error: 0.002444327475
  phi_rms_residual: 0.002494710968
  friction_determined: true
inclines:               # per incline: steady kinetic energy per grain (m_S g d_S)
  - {inclination_deg: 29, kinetic_energy: 55.22745003, settle_time: 185}
  - {inclination_deg: 27, kinetic_energy: 52.85153179, settle_time: 100}
  - {inclination_deg: 25, kinetic_energy: 21.0340808, settle_time: 115}
  - {inclination_deg: 23, kinetic_energy: 5.543442138, settle_time: 110}
  - {inclination_deg: 22, kinetic_energy: 1.990570097, settle_time: 100}
conditions:
  depth: 20
  box: [10, 10]
  average_time: 100
  exclude_base: 2
  exclude_surface: 3
  contact: {stiffness: 200000, friction: 0.5, restitution: 0.88, time_step: 0.0001}
  seed: 2
  grains: 2292
  wall_time_s: 0.005442136
