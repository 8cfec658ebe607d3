# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 897c913778c2-dirty)"
case: "cases/fig3b_fT050.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f05/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  rheology.mu_2: {value: 0.98878862, ci95: [0.96924464, 1.0083326], se: 0.0098497215, start: 0.92141258, determined: true}
A: {value: 2.2071981, ci95: [2.2037044, 2.2106918]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.13190896, u: 0.77092333}
rms_after: {f_L: 0.13122243, u: 0.12414673}
notes:
  - "1 window(s) at the end left out (not a whole block)"
