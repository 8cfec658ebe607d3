# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/fig2b_theta29.yaml"
reference: "validation_data/dem_mixture_fig2b_29deg/run"
reference_averaging: "120 windows from t = 2550 to 4950 in 24 blocks of 100 (standard errors over blocks; against 6 blocks of 400 the errors' squares grow by g = 1.01 (f_L), 1.9 (u), 0.76 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case (flow.height)
reference_surface: 28.056116   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 12
f_L_rms: 0.12846122
f_L_max_abs: 0.24856837
f_L_chi2_per_point: 2643.7167
f_L_rms_above_base_layer: 0.13041619   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 918.50566
u_rms: 1.089949
u_max_abs: 2.0344406
u_chi2_per_point: 4476.6791
phi_rms: 0.013193828
phi_max_abs: 0.036849971
# 12 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 9.54374, s_inf_se: 0.0533509, time_constant: 645.449, time_constant_se: 23.2024, residual_tau: 17.3, approach_made: 0.9996, rms: 0.141}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 2550   # sqrt(d_S/g)
averaged_blocks: 24
dem_windows: 250
block_correlation: {long_block_time: 400, long_blocks: 6, g_f_L: 1.01, g_u: 1.9, g_phi: 0.76, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.06812, 0.00099], b_large: [0.02209, 0.00062], b_mix: [0.0392, 0.00066], shear_rate: [0.7431, 0.0036], height: [15.07, 0.052], windows: 123}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.067581442   # large fraction at the base, f_L(0) (1)
prediction_A: 1.3748243   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.52328575   # packing fraction phi(I) (1)
prediction_surface_velocity: 20.28313   # u(h) (sqrt(g d_S))
notes:
  - "3 window(s) at the end left out (not a whole block)"
  - "the reference's surface (28.06 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
