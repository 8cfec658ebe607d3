# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "docs/validation/fig3b_r2_fT020/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
reference_averaging: "100 windows from t = 3010 to 5010 in 20 blocks of 100 (standard errors over blocks; against 5 blocks of 400 the errors' squares grow by g = 1.37 (f_L), 2.08 (u), 1.26 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case
reference_surface: 25.976364   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.037162757
f_L_max_abs: 0.063552292
f_L_rms_above_base_layer: 0.037794263   # bins with y >= 1 d_S only
u_rms: 0.45479281
u_max_abs: 0.70011706
u_chi2_per_point: 390.7215
phi_rms: 0.016099916
phi_max_abs: 0.04396343
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 12.3626, s_inf_se: 0.022305, time_constant: 760.263, time_constant_se: 7.97669, residual_tau: 5.39, approach_made: 0.9986, rms: 0.096}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 3010   # sqrt(d_S/g)
averaged_blocks: 20
dem_windows: 250
block_correlation: {long_block_time: 400, long_blocks: 5, g_f_L: 1.37, g_u: 2.08, g_phi: 1.26, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.04329, 0.0013], b_large: [0.005709, 0.0018], b_mix: [0.04148, 0.0012], shear_rate: [0.4366, 0.0063], height: [13.71, 0.026], windows: 26}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.014995928   # large fraction at the base, f_L(0) (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (1)
prediction_surface_velocity: 9.6510841   # u(h) (sqrt(g d_S))
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
