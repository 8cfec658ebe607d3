# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/transient_fig2a_well_mixed.yaml"
reference: "validation_data/dem_mixture_fig2a/run"
reference_averaging: "70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.49 (f_L), 1.82 (u), 1.11 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case (flow.height)
reference_surface: 25.959841   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.034067626
f_L_max_abs: 0.071075459
f_L_chi2_per_point: 383.65418
f_L_rms_above_base_layer: 0.032030587   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 39.390059
u_rms: 0.40022035
u_max_abs: 0.64786141
u_chi2_per_point: 298.10405
phi_rms: 0.011908631
phi_max_abs: 0.026234247
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
separation_rms: 1.1050432   # y_L - y_S against time, over the reference's 250 times (d_S)
separation_approach_reference: {s_inf: 10.8, s_inf_se: 0.0319, time_constant: 911.66, time_constant_se: 13.6, determined: true}   # SA1 over the same times: s_inf in d_S, T in sqrt(d_S/g)
separation_approach_prediction: {s_inf: 10.092, time_constant: 1213.4, determined: true}
separation_time_constant_ratio: 1.33096   # the prediction's T over the reference's: > 1, the prediction segregates slower
steady_shown: true
plateau_fit: {s_inf: 10.7999, s_inf_se: 0.031935, time_constant: 911.657, time_constant_se: 13.5509, residual_tau: 10.3, approach_made: 0.9958, rms: 0.0868}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 3590   # sqrt(d_S/g)
averaged_blocks: 14
dem_windows: 250
block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.49, g_u: 1.82, g_phi: 1.11, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
prediction_f_0L: 0.064252033   # f_L in the base cell (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (uniform) (1)
prediction_surface_velocity: 8.9535972   # u in the top cell (sqrt(g d_S))
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "the reference's surface (25.96 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
