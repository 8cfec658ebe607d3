# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/fig3a_fT020.yaml"
reference: "validation_data/dem_mixture_fig3a_fT020/run"
reference_averaging: "125 windows from t = 2510 to 5010 in 25 blocks of 100 (standard errors over blocks; against 5 blocks of 500 the errors' squares grow by g = 3.36 (f_L), 4.85 (u), 1.25 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case (flow.height)
reference_surface: 26.144093   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.093842523
f_L_max_abs: 0.27655234
f_L_chi2_per_point: 769.73543
f_L_rms_above_base_layer: 0.095776782   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 41.328223
u_rms: 0.10347191
u_max_abs: 0.30856054
u_chi2_per_point: 14.603399
phi_rms: 0.0080143015
phi_max_abs: 0.025380288
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: false
plateau_fit: {s_inf: 12.3593, s_inf_se: 0.074532, time_constant: 1458.64, time_constant_se: 31.2817, residual_tau: 12, approach_made: 0.9671, rms: 0.11}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 2510   # sqrt(d_S/g)
averaged_blocks: 25
dem_windows: 250
block_correlation: {long_block_time: 500, long_blocks: 5, g_f_L: 3.36, g_u: 4.85, g_phi: 1.25, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.04545, 0.00081], b_large: [0.01449, 0.0011], b_mix: [0.04283, 0.00077], shear_rate: [0.423, 0.0029], height: [13.64, 0.0095], windows: 125}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.0019495057   # large fraction at the base, f_L(0) (1)
prediction_A: 1.5459794   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (1)
prediction_surface_velocity: 10.083131   # u(h) (sqrt(g d_S))
notes:
  - "the run has not made 98% of its fitted approach to the plateau (made 96.7%); averaged over its last half, which is not shown steady"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
