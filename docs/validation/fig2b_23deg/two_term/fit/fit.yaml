# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig2b_23deg/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
points: 50
converged: true   # ftol
condition: 90.961692   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.053916548, ci95: [0.048959961, 0.058873134], se: 0.0024651853, start: 0.05, determined: true, at_limit: false}
  segregation.quadratic_coefficient: {value: -0.050602174, ci95: [-0.057195485, -0.044008863], se: 0.0032792192, start: 0.05, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.9783]
  - [-0.9783, 1]
rms_before: {f_L: 0.13879033, u: 0.26252293}
rms_after: {f_L: 0.026129429, u: 0.17692576}
notes:
  - "2 window(s) at the end left out (not a whole block)"
