# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 6d4c309e4013-dirty)"
case: "docs/validation/fig3b_r2_fT080/percolation/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  segregation.percolation_coefficient: {value: 0.053505047, ci95: [0.0475081, 0.059501994], se: 0.0029841868, start: 0.26, determined: true, at_limit: false}
rms_before: {f_L: 0.19644779, u: 0.80095706}
rms_after: {f_L: 0.064133454, u: 0.42195457}
notes:
  - "3 window(s) at the end left out (not a whole block)"
