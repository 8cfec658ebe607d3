# segrheo compare: prediction - reference per reference bin (comparison.csv).
# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.
# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.
written_by: "segrheo 0.1.0 (commit fbf61f6d88a0-dirty)"
case: "cases/fig3a_fT080.yaml"
reference: "validation_data/dem_mixture_fig3a_fT080/run"
reference_averaging: "120 windows from t = 2570 to 4970 in 24 blocks of 100 (standard errors over blocks; against 6 blocks of 400 the errors' squares grow by g = 1.17 (f_L), 1.24 (u), 1.32 (phi), and are multiplied by max(1, g) (SA4))"
layer_height: 25   # h of the prediction, from the case (flow.height)
reference_surface: 26.140597   # where the reference's phi falls to half its bulk value
y_range: [0, 25]
points: 50
points_outside_range: 7
f_L_rms: 0.08225116
f_L_max_abs: 0.37078745
f_L_rms_above_base_layer: 0.044735308   # bins with y >= 1 d_S only
u_rms: 1.0007022
u_max_abs: 1.8030767
u_chi2_per_point: 2931.8835
phi_rms: 0.01290857
phi_max_abs: 0.039006483
# 7 reference bin(s) outside y_range left out (above the layer: the reference's dilated surface, or --height-from reference)
steady_shown: true
plateau_fit: {s_inf: 10.6323, s_inf_se: 0.069937, time_constant: 650.571, time_constant_se: 26.7585, residual_tau: 22.1, approach_made: 0.9995, rms: 0.163}   # (SA1): s = y_L - y_S, d_S; errors with SA5's tau (windows)
averaged_from: 2570   # sqrt(d_S/g)
averaged_blocks: 24
dem_windows: 250
block_correlation: {long_block_time: 400, long_blocks: 6, g_f_L: 1.17, g_u: 1.24, g_phi: 1.32, applied: true}   # (SA4): the squared errors of the long blocks over those of the blocks, summed over the bins; applied: the errors were multiplied by sqrt(max(1, g))
dem_diffusivity: {b_small: [0.1157, 0.0053], b_large: [0.03661, 0.00082], b_mix: [0.03843, 0.00084], shear_rate: [0.2633, 0.003], height: [13.75, 0.013], windows: 122}   # [mean, se] over the steady windows; D / (d^2 gammadot) in the band about mid-height (docs/theory.md, SA3)
prediction_f_0L: 0.37489874   # large fraction at the base, f_L(0) (1)
prediction_A: 1.4264763   # segregation number alpha0 cot(theta)/(6 b c phi), Eq. 7 (1)
prediction_phi: 0.55873183   # packing fraction phi(I) (1)
prediction_surface_velocity: 5.8035092   # u(h) (sqrt(g d_S))
notes:
  - "2 window(s) at the end left out (not a whole block)"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
