# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit 4cf79734c40d)"
case: "cases/ternary_equal_volumes.yaml"
reference: "validation_data/dem_mixture_ternary/run"
reference_averaging: "130 windows from t = 2330 to 4930 in 26 blocks of 100 (standard errors over blocks; against 5 blocks of 500 the errors' squares grow by g = 2.93 (f_L), 2.45 (u), 1.63 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case
reference_surface: 25.716004   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 6
f_L_rms: 0.028427685
f_L_max_abs: 0.064384314
f_L_rms_above_base_layer: 0.026058128   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 1123.2421
u_rms: 0.52240309
u_max_abs: 0.78335733
u_chi2_per_point: 657.96981
phi_rms: 0.01666604
phi_max_abs: 0.037239075
f_small_rms: 0.049778006
f_small_max_abs: 0.15360361
f_medium_rms: 0.040627828
f_medium_max_abs: 0.091057232
f_medium_chi2_per_point: 1678.234
f_large_rms: 0.028427685
f_large_max_abs: 0.064384314
# 6 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
separation_rms: 3.4660997   # y_L - y_S against time, over the reference's 250 times (d_S)
separation_approach_reference: {s_inf: 13.704, s_inf_se: 0.0701, time_constant: 589.12, time_constant_se: 20.7, determined: true}   # SA1 over the same times: s_inf in d_S, T in sqrt(d_S/g)
separation_approach_prediction: {s_inf: 12.639, time_constant: 1604.9, determined: true}
separation_time_constant_ratio: 2.72426   # the prediction's T over the reference's: > 1, the prediction segregates slower
steady_shown: true
plateau_fit: {s_inf: 13.7038, s_inf_se: 0.0701197, time_constant: 589.122, time_constant_se: 20.7378, residual_tau: 16.1, approach_made: 0.9998, rms: 0.2}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 2330   # sqrt(d_S/g)
averaged_blocks: 26
dem_windows: 250
block_correlation: {long_block_time: 500, long_blocks: 5, g_f_L: 2.93, g_u: 2.45, g_phi: 1.63, g_species: [1.57, 2.97, 2.93], applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.1133, 0.0026], b_large: [0.01634, 0.00088], b_medium: [0.03695, 0.00097], b_mix: [0.03933, 0.00084], shear_rate: [0.2294, 0.0026], height: [13.61, 0.02], windows: 134}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.061381387   # fraction of the largest species in the base cell (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (uniform) (1)
prediction_surface_velocity: 7.7269267   # u in the top cell (sqrt(g d_S))
notes:
  - "4 window(s) at the end left out (not a whole block)"
