# The ternary of cases/ternary_equal_volumes.yaml (1, 1.5 and 2 d_S in equal volumes, 25 deg,
# 25 d_S deep) with the multi-component Gray & Thornton flux of Gray & Ancey (JFM 678, 535,
# 2011) instead of the force-based one: species i's segregation flux is sum_j S_ij f_i f_j with a
# constant speed S_ij per pair, and one constant diffusivity D (Gray & Chugunov 2006;
# docs/theory.md, "Mixtures of N species"). The profile depends on S_ij / D alone.
# Run:   segrheo run cases/ternary_gray_thornton.yaml     (writes out/ternary_gray_thornton/)
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)).
# The speeds have no universal values: these are the binary Gray & Thornton fits to the
# project's DEM mixtures with D = 0.05 (docs/validation.md: r = 1.5, Fig. 2(a)'s scene; r = 2,
# Fig. 3(b)'s f_T = 0.5) and, for the pair 2 in 1.5 (r = 4/3, no DEM mixture), a smaller value
# [assumed]; `segrheo fit CASE RUN --free segregation.pairs[0].segregation_speed,...` fits them.
description: "ternary 1 : 1.5 : 2 d_S in equal volumes, Gray & Ancey's multi-component flux"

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
  model: gray_thornton
  pairs:
    - {intruder: medium, bed: small, segregation_speed: 0.0144}   # [project DEM fit, r = 1.5]
    - {intruder: large, bed: small, segregation_speed: 0.0148}    # [project DEM fit, r = 2]
    - {intruder: large, bed: medium, segregation_speed: 0.01}     # [assumed]

diffusion:
  model: constant
  diffusivity: 0.05          # D, d_S sqrt(g d_S) [lit: Gray & Chugunov 2006 take D constant; value assumed]

rheology:
  model: mu_I
  mean_diameter: volume
  calibration: ../validation_data/dem_rheology_mono/run/calibration.yaml

solver:
  method: steady
  cells: 100

output:
  directory: ../out/ternary_gray_thornton
  plot: true
