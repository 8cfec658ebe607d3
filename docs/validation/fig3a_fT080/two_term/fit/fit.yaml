# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3a_fT080/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3a_fT080/run"
points: 50
converged: true   # ftol
condition: 26.923135   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.015402516, ci95: [0.010833928, 0.019971104], se: 0.002272212, start: 0.05, determined: true, at_limit: false}
  segregation.quadratic_coefficient: {value: 0.02312632, ci95: [0.0087061256, 0.037546515], se: 0.0071719625, start: 0.05, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.9284]
  - [-0.9284, 1]
rms_before: {f_L: 0.15702805, u: 0.55134949}
rms_after: {f_L: 0.044429503, u: 0.37303766}
notes:
  - "2 window(s) at the end left out (not a whole block)"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
