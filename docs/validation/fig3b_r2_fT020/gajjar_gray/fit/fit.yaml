# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3b_r2_fT020/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # ftol
condition: 13.609905   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.083518986, ci95: [0.070073581, 0.096964391], se: 0.0066871452, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 0.96325255, ci95: [0.92792849, 0.99857661], se: 0.017568614, start: 0.5, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.8631]
  - [0.8631, 1]
rms_before: {f_L: 0.11547024, u: 0.55958019}
rms_after: {f_L: 0.037162757, u: 0.45479281}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
