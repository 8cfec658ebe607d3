# segrheo compare: two references of one scene, b - a per bin both have (agreement.csv).
# s = sqrt(se_a^2 + se_b^2); chi2_per_point = mean ((b - a) / s)^2; within_95 = share of bins with |b - a| <= 1.96 s
# (agreement within the error bars: chi2_per_point near 1, within_95 near 0.95).
# Units: y in d_S; u in sqrt(g d_S); f_L and phi dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
a: "validation_data/dem_mixture_fig2a/run"
a_averaging: "70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.49 (f_L), 1.82 (u), 1.11 (phi), and are multiplied by max(1, g) (SA4))"
b: "validation_data/dem_mixture_fig2a_seed2/run"
b_averaging: "55 windows from t = 3910 to 5010 in 11 blocks of 100 (standard errors over blocks; against 5 blocks of 200 the errors' squares grow by g = 1.47 (f_L), 1.14 (u), 1.03 (phi), and are multiplied by max(1, g) (SA4))"
y_range: [0, 25.959841]   # d_S above the base
points: 52
unmatched_bins: 0
skipped_bins: 4   # matched, outside y_range
f_L_rms: 0.024582764
f_L_max_abs: 0.060470458
f_L_chi2_per_point: 3.77104
f_L_within_95: 0.73076923
f_L_above_base_layer_rms: 0.025068685
f_L_above_base_layer_max_abs: 0.060470458
f_L_above_base_layer_chi2_per_point: 3.8792782
f_L_above_base_layer_within_95: 0.72
u_rms: 0.072316529
u_max_abs: 0.11414156
u_chi2_per_point: 4.9808599
u_within_95: 0.5
phi_rms: 0.0024959047
phi_max_abs: 0.0067038306
phi_chi2_per_point: 1.2619374
phi_within_95: 0.94230769
a_steady_shown: true
a_plateau_fit: {s_inf: 10.7999, s_inf_se: 0.031935, time_constant: 911.657, time_constant_se: 13.5509, residual_tau: 10.3, approach_made: 0.9958, rms: 0.0868}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
a_averaged_from: 3590   # sqrt(d_S/g)
a_averaged_blocks: 14
a_dem_windows: 250
a_block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.49, g_u: 1.82, g_phi: 1.11, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_steady_shown: true
b_plateau_fit: {s_inf: 11.0049, s_inf_se: 0.0510121, time_constant: 990.105, time_constant_se: 21.8814, residual_tau: 10.4, approach_made: 0.9935, rms: 0.128}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
b_averaged_from: 3910   # sqrt(d_S/g)
b_averaged_blocks: 11
b_dem_windows: 250
b_block_correlation: {long_block_time: 200, long_blocks: 5, g_f_L: 1.47, g_u: 1.14, g_phi: 1.03, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_dem_diffusivity: {b_small: [0.07583, 0.002], b_large: [0.02357, 0.00081], b_mix: [0.04264, 0.0011], shear_rate: [0.2939, 0.0042], height: [13.61, 0.016], windows: 55}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
