# segrheo compare: two references of one scene, b - a per bin both have (agreement.csv).
# s = sqrt(se_a^2 + se_b^2); chi2_per_point = mean ((b - a) / s)^2; within_95 = share of bins with |b - a| <= 1.96 s
# (agreement within the error bars: chi2_per_point near 1, within_95 near 0.95).
# Units: y in d_S; u in sqrt(g d_S); f_L and phi dimensionless.
written_by: "segrheo 0.1.0 (commit 0a3a16722ecd)"
a: "validation_data/dem_mixture_fig2a/run"
a_averaging: "70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks)"
b: "validation_data/lammps_mixture_fig2a/run"
b_averaging: "60 windows from t = 3730 to 4930 in 12 blocks of 100 (standard errors over blocks)"
y_range: [0, 25.959841]   # d_S above the base
points: 52
unmatched_bins: 0
skipped_bins: 4   # matched, outside y_range
f_L_rms: 0.01712611
f_L_max_abs: 0.039817778
f_L_chi2_per_point: 3.4932649
f_L_within_95: 0.71153846
f_L_above_base_layer_rms: 0.017463591
f_L_above_base_layer_max_abs: 0.039817778
f_L_above_base_layer_chi2_per_point: 3.5541227
f_L_above_base_layer_within_95: 0.7
u_rms: 0.062662565
u_max_abs: 0.098529344
u_chi2_per_point: 6.4862359
u_within_95: 0.34615385
phi_rms: 0.0019862113
phi_max_abs: 0.0054094835
phi_chi2_per_point: 1.0261935
phi_within_95: 0.96153846
a_steady_shown: true
a_plateau_fit: {s_inf: 10.7999, s_inf_se: 0.00995433, time_constant: 911.657, time_constant_se: 4.2239, approach_made: 0.9958, rms: 0.0868}   # (SA1): s = y_L - y_S, d_S
a_averaged_from: 3590   # sqrt(d_S/g)
a_averaged_blocks: 14
a_dem_windows: 250
b_steady_shown: true
b_plateau_fit: {s_inf: 10.9587, s_inf_se: 0.0111481, time_constant: 944.23, time_constant_se: 4.76647, approach_made: 0.9949, rms: 0.0943}   # (SA1): s = y_L - y_S, d_S
b_averaged_from: 3730   # sqrt(d_S/g)
b_averaged_blocks: 12
b_dem_windows: 250
