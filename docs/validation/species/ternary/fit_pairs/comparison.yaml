# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit ae6931c6bc44)"
case: "cases/ternary_equal_volumes.yaml"
reference: "validation_data/dem_mixture_ternary/run"
reference_averaging: "30 windows from t = 4390 to 4990 in 6 blocks of 100 (standard errors over blocks; fewer than 10 blocks: no check of the errors against longer blocks (SA4))"
layer_height: 25   # h of the prediction, from the case
reference_surface: 25.759438   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 7
f_L_rms: 0.02589127
f_L_max_abs: 0.049903235
f_L_rms_above_base_layer: 0.025720728   # bins with y >= 1 d_S only
f_L_chi2_per_point_above_base_layer: 129.71075
u_rms: 0.5188203
u_max_abs: 0.78561696
u_chi2_per_point: 13984.583
phi_rms: 0.016732858
phi_max_abs: 0.04225382
f_small_rms: 0.045470754
f_small_max_abs: 0.13442554
f_medium_rms: 0.042662724
f_medium_max_abs: 0.10373523
f_medium_chi2_per_point: 2105.884
f_large_rms: 0.02589127
f_large_max_abs: 0.049903235
# 7 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
separation_rms: 2.1859403   # y_L - y_S against time, over the reference's 250 times (d_S)
separation_approach_reference: {s_inf: 13.704, s_inf_se: 0.0701, time_constant: 589.12, time_constant_se: 20.7, determined: true}   # SA1 over the same times: s_inf in d_S, T in sqrt(d_S/g)
separation_approach_prediction: {s_inf: 13.119, time_constant: 1186.6, determined: true}
separation_time_constant_ratio: 2.01424   # the prediction's T over the reference's: > 1, the prediction segregates slower
pair_separations:   # each pair of species adjacent in size: y_upper - y_lower against time over the same times (d_S); SA1 of each side (s_inf d_S, T sqrt(d_S/g); a reference that overshoots fitted from there on, and then no ratio); ratio: the prediction's T over the reference's
  - {upper: "medium", lower: "small", rms: 1.34264, reference: {s_inf: 6.7154, s_inf_se: 0.0213, time_constant: 398.07, time_constant_se: 59.5}, prediction: {s_inf: 6.5536, time_constant: 1005.5}, reference_overshoots: true, time_constant_ratio: null}
  - {upper: "large", lower: "medium", rms: 0.922045, reference: {s_inf: 6.9632, s_inf_se: 0.147, time_constant: 951.6, time_constant_se: 105}, prediction: {s_inf: 6.6355, time_constant: 1416.7}, time_constant_ratio: 1.48874}
steady_shown: true
plateau_fit: {s_inf: 13.7038, s_inf_se: 0.0701197, time_constant: 589.122, time_constant_se: 20.7378, residual_tau: 16.1, approach_made: 0.9998, rms: 0.2}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 4390   # sqrt(d_S/g)
averaged_blocks: 6
dem_windows: 250
pair_plateau_fits: [{upper: "medium", lower: "small", s_inf: 6.7154, s_inf_se: 0.0213, time_constant: 398.07, time_constant_se: 59.5, approach_made: 0.9958, determined: true}, {upper: "large", lower: "medium", s_inf: 6.9632, s_inf_se: 0.147, time_constant: 951.6, time_constant_se: 105, approach_made: 0.9947, determined: true}]   # (SA1) of each pair adjacent in size: y_upper - y_lower, d_S
dem_diffusivity: {b_small: [0.1163, 0.0049], b_large: [0.01842, 0.0022], b_medium: [0.03628, 0.0019], b_mix: [0.03886, 0.0017], shear_rate: [0.2313, 0.0035], height: [13.65, 0.03], windows: 31}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.028170703   # fraction of the largest species in the base cell (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (uniform) (1)
prediction_surface_velocity: 7.7745748   # u in the top cell (sqrt(g d_S))
notes:
  - "averaged from t = 4377, where the separation of the species 1 and 2 by size has made 98% of its approach (the largest and the smallest species' at t = 2325)"
  - "1 window(s) at the end left out (not a whole block)"
  - "only 6 blocks of 100: the standard errors are not checked against longer blocks (SA4) and may understate a slowly fluctuating flow's"
  - "the reference's surface (25.76 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
