# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "docs/validation/fig3b_r2_fT080/percolation/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
reference_averaging: "195 windows from t = 1050 to 4950 in 39 blocks of 100 (standard errors over blocks; against 5 blocks of 700 the errors' squares grow by g = 1.66 (f_L), 3.77 (u), 1.05 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case
reference_surface: 25.688881   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 7
f_L_rms: 0.064111974
f_L_max_abs: 0.19130658
f_L_rms_above_base_layer: 0.058520312   # bins with y >= 1 d_S only
u_rms: 0.42204006
u_max_abs: 0.62112683
u_chi2_per_point: 150.73699
phi_rms: 0.027589169
phi_max_abs: 0.065603285
# 7 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 10.6285, s_inf_se: 0.0259078, time_constant: 258.828, time_constant_se: 6.8517, residual_tau: 6.35, approach_made: 1, rms: 0.144}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 1050   # sqrt(d_S/g)
averaged_blocks: 39
dem_windows: 250
block_correlation: {long_block_time: 700, long_blocks: 5, g_f_L: 1.66, g_u: 3.77, g_phi: 1.05, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.2467, 0.025], b_large: [0.03298, 0.00093], b_mix: [0.03358, 0.00094], shear_rate: [0.1835, 0.0033], height: [13.65, 0.013], windows: 188}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.11428696   # large fraction at the base, f_L(0) (1)
prediction_phi: 0.56144046   # packing fraction phi(I) (1)
prediction_surface_velocity: 6.2295242   # u(h) (sqrt(g d_S))
notes:
  - "3 window(s) at the end left out (not a whole block)"
