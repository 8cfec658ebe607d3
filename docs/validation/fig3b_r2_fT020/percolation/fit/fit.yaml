# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 7fd13b9a4ba3-dirty)"
case: "docs/validation/fig3b_r2_fT020/percolation/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  segregation.percolation_coefficient: {value: 0.079813346, ci95: [0.06005916, 0.099567533], se: 0.0098300323, start: 0.26, determined: true, at_limit: false}
rms_before: {f_L: 0.13026994, u: 0.22600112}
rms_after: {f_L: 0.096092082, u: 0.29318349}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
