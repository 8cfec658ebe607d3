# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 453e4367504f-dirty)"
case: "docs/validation/fig2b_23deg/percolation/case.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  segregation.percolation_coefficient: {value: 0.061402178, ci95: [0.053125249, 0.069679107], se: 0.0041187462, start: 0.26, determined: true, at_limit: false}
rms_before: {f_L: 0.15885987, u: 0.27333386}
rms_after: {f_L: 0.071424144, u: 0.18831755}
notes:
  - "2 window(s) at the end left out (not a whole block)"
