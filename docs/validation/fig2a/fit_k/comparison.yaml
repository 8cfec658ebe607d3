# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit d6630ee15a04-dirty)"
case: "cases/fig2a_quadratic.yaml"
reference: "validation_data/dem_mixture_fig2a/run"
reference_averaging: "70 windows from t = 3590 to 4990 in 14 blocks of 100 (standard errors over blocks; against 7 blocks of 200 the errors' squares grow by g = 1.49 (f_L), 1.82 (u), 1.11 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case
reference_surface: 25.959841   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.033264453
f_L_max_abs: 0.072861164
f_L_chi2_per_point: 433.06653
f_L_rms_above_base_layer: 0.030754997   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 44.143277
u_rms: 0.39005967
u_max_abs: 0.63696258
u_chi2_per_point: 284.13382
phi_rms: 0.011908631
phi_max_abs: 0.026234247
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 10.7999, s_inf_se: 0.031935, time_constant: 911.657, time_constant_se: 13.5509, residual_tau: 10.3, approach_made: 0.9958, rms: 0.0868}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 3590   # sqrt(d_S/g)
averaged_blocks: 14
dem_windows: 250
block_correlation: {long_block_time: 200, long_blocks: 7, g_f_L: 1.49, g_u: 1.82, g_phi: 1.11, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
prediction_f_0L: 0.06724969   # large fraction at the base, f_L(0) (1)
prediction_A: 1.4195944   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (1)
prediction_surface_velocity: 8.945398   # u(h) (sqrt(g d_S))
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "the reference's surface (25.96 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
