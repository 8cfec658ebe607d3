# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 6d4c309e4013-dirty)"
case: "docs/validation/fig3b_r2_fT080/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # ftol
condition: 29.558236   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.032786861, ci95: [0.021501297, 0.044072425], se: 0.0056129368, start: 0.05, determined: true, at_limit: false}
  segregation.quadratic_coefficient: {value: 0.012326671, ci95: [-0.018647381, 0.043300722], se: 0.015405113, start: 0.05, determined: true, at_limit: false}
rms_before: {f_L: 0.12320305, u: 0.62674824}
rms_after: {f_L: 0.063786858, u: 0.41845626}
notes:
  - "3 window(s) at the end left out (not a whole block)"
