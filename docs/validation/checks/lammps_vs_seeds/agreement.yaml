# segrheo compare: two references of one scene, b - a per bin both have (agreement.csv).
# s = sqrt(se_a^2 + se_b^2); chi2_per_point = mean ((b - a) / s)^2; within_95 = share of bins with |b - a| <= 1.96 s
# (agreement within the error bars: chi2_per_point near 1, within_95 near 0.95).
# Units: y in d_S; u in sqrt(g d_S); f_L and phi dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
a: "validation_data/lammps_mixture_fig2a/run"
a_averaging: "60 windows from t = 3730 to 4930 in 12 blocks of 100 (standard errors over blocks; against 6 blocks of 200 the errors' squares grow by g = 1.16 (f_L), 1.1 (u), 0.973 (phi), and are multiplied by max(1, g) (SA4))"
b: "validation_data/dem_mixture_fig2a/run + validation_data/dem_mixture_fig2a_seed2/run + validation_data/dem_mixture_fig2a_seed3/run"
b_averaging: "mean of 3 independent runs over their common bins, standard errors from the runs' scatter (docs/theory.md, RE1-RE3; kappa^2 f_L 4.23, u 4.61, phi 1.44); run 1: 70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.49 (f_L), 1.82 (u), 1.11 (phi), and are multiplied by max(1, g) (SA4)); run 2: 55 windows from t = 3910 to 5010 in 11 blocks of 100 (standard errors over blocks; against 5 blocks of 200 the errors' squares grow by g = 1.47 (f_L), 1.14 (u), 1.03 (phi), and are multiplied by max(1, g) (SA4)); run 3: 70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.37 (f_L), 1.07 (u), 0.911 (phi), and are multiplied by max(1, g) (SA4))"
b_runs: 3   # an ensemble: the runs' mean, its errors from their scatter (RE1-RE3)
single_run_error: {f_L: 2.058, u: 2.147, phi: 1.198}   # the single run's block error times the ensemble's kappa (RE3)
y_range: [0, 25.966328]   # d_S above the base
points: 52
unmatched_bins: 0
skipped_bins: 4   # matched, outside y_range
f_L_rms: 0.0097297116
f_L_max_abs: 0.019785257
f_L_chi2_per_point: 0.66848535
f_L_within_95: 0.96153846
f_L_above_base_layer_rms: 0.0099189986
f_L_above_base_layer_max_abs: 0.019785257
f_L_above_base_layer_chi2_per_point: 0.63794914
f_L_above_base_layer_within_95: 0.96
u_rms: 0.04781305
u_max_abs: 0.075744167
u_chi2_per_point: 1.1813506
u_within_95: 1
phi_rms: 0.0023135811
phi_max_abs: 0.0073578907
phi_chi2_per_point: 1.2138656
phi_within_95: 0.90384615
a_steady_shown: true
a_plateau_fit: {s_inf: 10.9587, s_inf_se: 0.0297956, time_constant: 944.23, time_constant_se: 12.7394, residual_tau: 7.14, approach_made: 0.9949, rms: 0.0943}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
a_averaged_from: 3730   # sqrt(d_S/g)
a_averaged_blocks: 12
a_dem_windows: 250
a_block_correlation: {long_block_time: 200, long_blocks: 6, g_f_L: 1.16, g_u: 1.1, g_phi: 0.973, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_run1_source: "validation_data/dem_mixture_fig2a/run"
b_run1_steady_shown: true
b_run1_plateau_fit: {s_inf: 10.7999, s_inf_se: 0.031935, time_constant: 911.657, time_constant_se: 13.5509, residual_tau: 10.3, approach_made: 0.9958, rms: 0.0868}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
b_run1_averaged_from: 3590   # sqrt(d_S/g)
b_run1_averaged_blocks: 14
b_run1_dem_windows: 250
b_run1_block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.49, g_u: 1.82, g_phi: 1.11, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_run2_source: "validation_data/dem_mixture_fig2a_seed2/run"
b_run2_steady_shown: true
b_run2_plateau_fit: {s_inf: 11.0049, s_inf_se: 0.0510121, time_constant: 990.105, time_constant_se: 21.8814, residual_tau: 10.4, approach_made: 0.9935, rms: 0.128}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
b_run2_averaged_from: 3910   # sqrt(d_S/g)
b_run2_averaged_blocks: 11
b_run2_dem_windows: 250
b_run2_block_correlation: {long_block_time: 200, long_blocks: 5, g_f_L: 1.47, g_u: 1.14, g_phi: 1.03, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_run2_dem_diffusivity: {b_small: [0.07583, 0.002], b_large: [0.02357, 0.00081], b_mix: [0.04264, 0.0011], shear_rate: [0.2939, 0.0042], height: [13.61, 0.016], windows: 55}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
b_run3_source: "validation_data/dem_mixture_fig2a_seed3/run"
b_run3_steady_shown: true
b_run3_plateau_fit: {s_inf: 10.6899, s_inf_se: 0.0741553, time_constant: 909.023, time_constant_se: 32.5132, residual_tau: 20.5, approach_made: 0.9958, rms: 0.143}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
b_run3_averaged_from: 3590   # sqrt(d_S/g)
b_run3_averaged_blocks: 14
b_run3_dem_windows: 250
b_run3_block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.37, g_u: 1.07, g_phi: 0.911, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
b_run3_dem_diffusivity: {b_small: [0.07249, 0.0023], b_large: [0.0247, 0.00095], b_mix: [0.04289, 0.0013], shear_rate: [0.2952, 0.0025], height: [13.63, 0.013], windows: 71}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
b_run_scatter: {runs: 3, bins: 56, f_L_kappa2: 4.234, f_L_ratio: 4.234, u_kappa2: 4.608, u_ratio: 4.608, phi_kappa2: 1.436, phi_ratio: 1.436}   # docs/theory.md, RE2
