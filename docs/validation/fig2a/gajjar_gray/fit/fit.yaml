# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig2a/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig2a/run"
points: 50
converged: true   # ftol
condition: 14.867348   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.028506197, ci95: [0.024544002, 0.032468392], se: 0.0019706192, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 0.86919199, ci95: [0.77758492, 0.96079906], se: 0.045561275, start: 0.5, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.874]
  - [0.874, 1]
rms_before: {f_L: 0.04646558, u: 0.39576287}
rms_after: {f_L: 0.035697927, u: 0.38379128}
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "the reference's surface (25.96 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
