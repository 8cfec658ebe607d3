# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 453e4367504f-dirty)"
case: "docs/validation/fig2b_23deg/gray_thornton/case.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.018843537, ci95: [0.017098482, 0.020588592], se: 0.00086837009, start: 0.02, determined: true, at_limit: false}
rms_before: {f_L: 0.049341054, u: 0.19240008}
rms_after: {f_L: 0.048481632, u: 0.18498614}
notes:
  - "2 window(s) at the end left out (not a whole block)"
