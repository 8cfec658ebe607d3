# Size and density together: the Fig. 2(a) scene (r = 1.5, f_T = 0.5, 25 deg) with large grains
# twice as dense as the small ones (docs/theory.md, "Density differences"). The large grains'
# mass R r^3 = 6.75 exceeds the bed's neutral mass m_N(1.5) = 4.45, so alpha0 = m_N / (R r^3) - 1 =
# -0.34 < 0: the large, heavy grains sink to the base. Size and density would balance at
# R = m_N / r^3 = 1.32, where the mixture stays mixed (try --set mixture.density_ratio=1.32).
# Run:   segrheo run cases/density_large_heavy.yaml     (writes out/density_large_heavy/)
# Units: length d_S, mass m_S, force m_S g (g = 1, time sqrt(d_S/g)); R = rho_L / rho_S.
# m_N, c, b and mu(I) as in cases/fig2a_quadratic.yaml (the project's DEM calibration, measured
# with grains of one density: m_N is a property of the bed, c and alpha(f) are carried over from
# size segregation [assumed]).
description: "r = 1.5, R = 2 (large and heavy), f_T = 0.5, theta = 25 deg: the large grains sink"

mixture:
  size_ratio: 1.5        # r = d_L/d_S
  large_fraction: 0.5    # f_T
  density_ratio: 2       # R = rho_L/rho_S [assumed: a glass-steel-like pair is about 3]

flow:
  inclination_deg: 25
  height: 25
  base_slip: 0

segregation:
  model: force_based
  alpha: quadratic       # alpha = alpha0 (1 - f)(1 + k f), k as fitted for size [paper]
  k: 1.5
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml

diffusion:
  model: shear_scaled
  calibration: ../validation_data/dem_intruders_r15/run/calibration.yaml

rheology:
  model: mu_I
  mean_diameter: volume
  calibration: ../validation_data/dem_rheology_mono/run/calibration.yaml

solver:
  method: auto           # steady: no closed form assumes a pressure that is not linear in depth

output:
  directory: ../out/density_large_heavy
  plot: true
