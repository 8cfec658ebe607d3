# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/fig2b_theta23.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
reference_averaging: "275 windows from t = 4470 to 9970 in 55 blocks of 100 (standard errors over blocks; against 5 blocks of 1100 the errors' squares grow by g = 1.98 (f_L), 1.44 (u), 1.3 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case (flow.height)
reference_surface: 25.428929   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 5
f_L_rms: 0.024514441
f_L_max_abs: 0.059613289
f_L_rms_above_base_layer: 0.024284262   # bins with y >= 1 d_S only
u_rms: 0.18946902
u_max_abs: 0.3236014
u_chi2_per_point: 253.08898
phi_rms: 0.011169861
phi_max_abs: 0.042844998
# 5 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 11.1773, s_inf_se: 0.0347781, time_constant: 1133.54, time_constant_se: 24.7774, residual_tau: 33.1, approach_made: 0.9998, rms: 0.0997}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 4470   # sqrt(d_S/g)
averaged_blocks: 55
dem_windows: 500
block_correlation: {long_block_time: 1100, long_blocks: 5, g_f_L: 1.98, g_u: 1.44, g_phi: 1.3, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.07743, 0.001], b_large: [0.02431, 0.00047], b_mix: [0.04356, 0.00061], shear_rate: [0.1497, 0.0014], height: [13.29, 0.0066], windows: 277}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.027417456   # large fraction at the base, f_L(0) (1)
prediction_A: 1.9844567   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.57483916   # packing fraction phi(I) (1)
prediction_surface_velocity: 4.7164079   # u(h) (sqrt(g d_S))
notes:
  - "2 window(s) at the end left out (not a whole block)"
