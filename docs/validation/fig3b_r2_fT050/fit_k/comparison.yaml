# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/fig3b_fT050.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f05/run"
reference_averaging: "145 windows from t = 2090 to 4990 in 29 blocks of 100 (standard errors over blocks; against 5 blocks of 500 the errors' squares grow by g = 1.44 (f_L), 2.72 (u), 1.11 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case
reference_surface: 25.458669   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.061579017
f_L_max_abs: 0.1252523
f_L_rms_above_base_layer: 0.062618326   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 25121.331
u_rms: 0.47400301
u_max_abs: 0.78278377
u_chi2_per_point: 301.98654
phi_rms: 0.025984364
phi_max_abs: 0.071712264
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 10.4456, s_inf_se: 0.0347399, time_constant: 526.82, time_constant_se: 13.265, residual_tau: 11.9, approach_made: 0.9999, rms: 0.12}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 2090   # sqrt(d_S/g)
averaged_blocks: 29
dem_windows: 250
block_correlation: {long_block_time: 500, long_blocks: 5, g_f_L: 1.44, g_u: 2.72, g_phi: 1.11, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.09724, 0.0017], b_large: [0.01532, 0.00049], b_mix: [0.0387, 0.00073], shear_rate: [0.2288, 0.002], height: [13.49, 0.013], windows: 146}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.022904341   # large fraction at the base, f_L(0) (1)
prediction_A: 1.7913107   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (1)
prediction_surface_velocity: 8.01132   # u(h) (sqrt(g d_S))
notes:
  - "1 window(s) at the end left out (not a whole block)"
