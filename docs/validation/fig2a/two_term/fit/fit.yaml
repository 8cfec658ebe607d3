# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig2a/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig2a/run"
points: 50
converged: true   # ftol
condition: 95.948664   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.043884482, ci95: [0.037829714, 0.049939249], se: 0.0030113716, start: 0.05, determined: true, at_limit: false}
  segregation.quadratic_coefficient: {value: -0.04376779, ci95: [-0.052238657, -0.035296924], se: 0.0042130317, start: 0.05, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.9794]
  - [-0.9794, 1]
rms_before: {f_L: 0.18251441, u: 0.62774128}
rms_after: {f_L: 0.041401167, u: 0.37962184}
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "the reference's surface (25.96 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
