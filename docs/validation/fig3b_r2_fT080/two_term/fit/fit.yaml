# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3b_r2_fT080/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # ftol
condition: 29.516741   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.032730595, ci95: [0.021486493, 0.043974696], se: 0.0055923152, start: 0.05, determined: true, at_limit: false}
  segregation.quadratic_coefficient: {value: 0.01247767, ci95: [-0.018388265, 0.043343606], se: 0.015351341, start: 0.05, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.9345]
  - [-0.9345, 1]
rms_before: {f_L: 0.1235491, u: 0.62711163}
rms_after: {f_L: 0.063756703, u: 0.418512}
notes:
  - "3 window(s) at the end left out (not a whole block)"
