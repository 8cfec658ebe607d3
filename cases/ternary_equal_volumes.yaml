# Three sizes in equal volumes: d = 1, 1.5 and 2 d_S, f = 1/3 each, flowing at 25 deg, 25 d_S deep
# (the Fig. 2(a) scene with a third species; docs/theory.md, "Mixtures of N species"). Every pair
# of species exchanges by the binary force-based flux of its own size ratio, so the 2 d_S grains
# rise to the surface, the 1 d_S grains sink to the base and the 1.5 d_S grains collect between.
# Run:   segrheo run cases/ternary_equal_volumes.yaml     (writes out/ternary_equal_volumes/)
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
# The pairs' neutral masses are the project's DEM calibrations where they exist (r = 1.5 and 2,
# validation_data/dem_intruders_r15 and dem_intruders_r2_steady); the pair 2 in 1.5 (r = 4/3)
# has none: its alpha0 = 0.213 is interpolated linearly in r between alpha0(1) = 0 and the
# calibrated alpha0(1.5) = m_N / r^3 - 1 = 0.320 [assumed, not measured], m_N = 1.213 (4/3)^3 =
# 2.876 in units of the 1.5 d_S grain's mass. k as the paper fits it for r = 1.5 and 2, and 1.5
# for r = 4/3 [assumed].
description: "ternary 1 : 1.5 : 2 d_S in equal volumes, theta = 25 deg"

mixture:
  species:
    - {name: small, diameter: 1}
    - {name: medium, diameter: 1.5}
    - {name: large, diameter: 2}
  fractions: [0.333333333333333, 0.333333333333333, 0.333333333333334]

flow:
  inclination_deg: 25
  height: 25
  base_slip: 0

segregation:
  model: force_based
  alpha: quadratic            # each pair: alpha0 (1 + k f_intruder), times f_bed in the flux
  drag_coefficient: 3.074     # c, the r = 1.5 calibration [validation_data/dem_intruders_r15]
  pairs:
    - {intruder: medium, bed: small, neutral_mass: 4.454, k: 1.5}   # [project DEM; k paper]
    - {intruder: large, bed: small, neutral_mass: 10.88, k: 2, drag_coefficient: 2.765}  # [project DEM, r = 2; k paper]
    - {intruder: large, bed: medium, neutral_mass: 2.876, k: 1.5}   # [assumed, see above]

diffusion:
  model: shear_scaled
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml

rheology:
  model: mu_I
  mean_diameter: volume
  calibration: ../validation_data/dem_rheology_mono/run/calibration.yaml

solver:
  method: steady         # time stepping from well mixed, then Newton on the steady equations
  cells: 100

output:
  directory: ../out/ternary_equal_volumes
  plot: true
