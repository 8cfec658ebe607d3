# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/fig2a_quadratic.yaml"
reference: "validation_data/dem_mixture_fig2a/run + validation_data/dem_mixture_fig2a_seed2/run + validation_data/dem_mixture_fig2a_seed3/run"
reference_averaging: "mean of 3 independent runs over their common bins, standard errors from the runs' scatter (docs/theory.md, RE1-RE3; kappa^2 f_L 4.23, u 4.61, phi 1.44); run 1: 70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.49 (f_L), 1.82 (u), 1.11 (phi), and are multiplied by max(1, g) (SA4)); run 2: 55 windows from t = 3910 to 5010 in 11 blocks of 100 (standard errors over blocks; against 5 blocks of 200 the errors' squares grow by g = 1.47 (f_L), 1.14 (u), 1.03 (phi), and are multiplied by max(1, g) (SA4)); run 3: 70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.37 (f_L), 1.07 (u), 0.911 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case (flow.height)
reference_surface: 25.966328   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.027644528
f_L_max_abs: 0.067554736
f_L_chi2_per_point: 677.08199
f_L_rms_above_base_layer: 0.024758553   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 20.366418
u_rms: 0.38267574
u_max_abs: 0.62768584
u_chi2_per_point: 206.0824
phi_rms: 0.011751547
phi_max_abs: 0.026212616
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
run1_source: "validation_data/dem_mixture_fig2a/run"
run1_steady_shown: true
run1_plateau_fit: {s_inf: 10.7999, s_inf_se: 0.031935, time_constant: 911.657, time_constant_se: 13.5509, residual_tau: 10.3, approach_made: 0.9958, rms: 0.0868}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
run1_averaged_from: 3590   # sqrt(d_S/g)
run1_averaged_blocks: 14
run1_dem_windows: 250
run1_block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.49, g_u: 1.82, g_phi: 1.11, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
run2_source: "validation_data/dem_mixture_fig2a_seed2/run"
run2_steady_shown: true
run2_plateau_fit: {s_inf: 11.0049, s_inf_se: 0.0510121, time_constant: 990.105, time_constant_se: 21.8814, residual_tau: 10.4, approach_made: 0.9935, rms: 0.128}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
run2_averaged_from: 3910   # sqrt(d_S/g)
run2_averaged_blocks: 11
run2_dem_windows: 250
run2_block_correlation: {long_block_time: 200, long_blocks: 5, g_f_L: 1.47, g_u: 1.14, g_phi: 1.03, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
run2_dem_diffusivity: {b_small: [0.07583, 0.002], b_large: [0.02357, 0.00081], b_mix: [0.04264, 0.0011], shear_rate: [0.2939, 0.0042], height: [13.61, 0.016], windows: 55}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
run3_source: "validation_data/dem_mixture_fig2a_seed3/run"
run3_steady_shown: true
run3_plateau_fit: {s_inf: 10.6899, s_inf_se: 0.0741553, time_constant: 909.023, time_constant_se: 32.5132, residual_tau: 20.5, approach_made: 0.9958, rms: 0.143}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
run3_averaged_from: 3590   # sqrt(d_S/g)
run3_averaged_blocks: 14
run3_dem_windows: 250
run3_block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.37, g_u: 1.07, g_phi: 0.911, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
run3_dem_diffusivity: {b_small: [0.07249, 0.0023], b_large: [0.0247, 0.00095], b_mix: [0.04289, 0.0013], shear_rate: [0.2952, 0.0025], height: [13.63, 0.013], windows: 71}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
run_scatter: {runs: 3, bins: 56, f_L_kappa2: 4.234, f_L_ratio: 4.234, u_kappa2: 4.608, u_ratio: 4.608, phi_kappa2: 1.436, phi_ratio: 1.436}   # docs/theory.md, RE2
prediction_f_0L: 0.063258509   # large fraction at the base, f_L(0) (1)
prediction_A: 1.4195944   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (1)
prediction_surface_velocity: 8.956122   # u(h) (sqrt(g d_S))
notes:
  - "validation_data/dem_mixture_fig2a/run: 1 window(s) at the end left out (not a whole block)"
  - "validation_data/dem_mixture_fig2a_seed3/run: 1 window(s) at the end left out (not a whole block)"
  - "the runs scatter by more than their block errors say: kappa^2 = 4.23 for f_L (RE2); each run's own error bars are too small by a factor of 2.06"
  - "the reference's surface (25.97 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
