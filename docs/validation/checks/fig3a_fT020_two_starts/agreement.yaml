# segrheo compare: two references of one scene, b - a per bin both have (agreement.csv).
# s = sqrt(se_a^2 + se_b^2); chi2_per_point = mean ((b - a) / s)^2; within_95 = share of bins with |b - a| <= 1.96 s
# (agreement within the error bars: chi2_per_point near 1, within_95 near 0.95).
# Units: y in d_S; u in sqrt(g d_S); f_L and phi dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
a: "validation_data/dem_mixture_fig3a_fT020/run"
a_averaging: "125 windows from t = 2510 to 5010 in 25 blocks of 100 (standard errors over blocks; against 5 blocks of 500 the errors' squares grow by g = 3.36 (f_L), 4.85 (u), 1.25 (phi), and are multiplied by max(1, g) (SA4))"
b: "validation_data/dem_mixture_fig3a_fT020_presegregated/run"
b_averaging: "125 windows from t = 2510 to 5010 in 25 blocks of 100 (standard errors over blocks; against 5 blocks of 500 the errors' squares grow by g = 1.58 (f_L), 1.44 (u), 1.04 (phi), and are multiplied by max(1, g) (SA4))"
y_range: [0, 26.144093]   # d_S above the base
points: 52
unmatched_bins: 0
skipped_bins: 4   # matched, outside y_range
f_L_rms: 0.036046796
f_L_max_abs: 0.089487153
f_L_chi2_per_point: 9.3721803
f_L_within_95: 0.26923077
f_L_above_base_layer_rms: 0.036760647
f_L_above_base_layer_max_abs: 0.089487153
f_L_above_base_layer_chi2_per_point: 9.7273822
f_L_above_base_layer_within_95: 0.24
u_rms: 0.17587602
u_max_abs: 0.25136084
u_chi2_per_point: 10.422237
u_within_95: 0.23076923
phi_rms: 0.0020762838
phi_max_abs: 0.0059471401
phi_chi2_per_point: 2.7152902
phi_within_95: 0.78846154
a_steady_shown: false
a_plateau_fit: {s_inf: 12.3593, s_inf_se: 0.074532, time_constant: 1458.64, time_constant_se: 31.2817, residual_tau: 12, approach_made: 0.9671, rms: 0.11}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
a_averaged_from: 2510   # sqrt(d_S/g)
a_averaged_blocks: 25
a_dem_windows: 250
a_block_correlation: {long_block_time: 500, long_blocks: 5, g_f_L: 3.36, g_u: 4.85, g_phi: 1.25, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
a_dem_diffusivity: {b_small: [0.04545, 0.00081], b_large: [0.01449, 0.0011], b_mix: [0.04283, 0.00077], shear_rate: [0.423, 0.0029], height: [13.64, 0.0095], windows: 125}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
b_steady_shown: false
b_plateau_fit: {s_inf: -2115.71, s_inf_se: 8.02962e+06, time_constant: 3.558e+07, time_constant_se: 1.3425e+11, residual_tau: 8.45, approach_made: 0.00014, rms: 0.0862}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
b_averaged_from: 2510   # sqrt(d_S/g)
b_averaged_blocks: 25
b_dem_windows: 250
b_block_correlation: {long_block_time: 500, long_blocks: 5, g_f_L: 1.58, g_u: 1.44, g_phi: 1.04, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_dem_diffusivity: {b_small: [0.04334, 0.00095], b_large: [0.016, 0.0025], b_mix: [0.04245, 0.00095], shear_rate: [0.4348, 0.0019], height: [13.69, 0.013], windows: 92}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
