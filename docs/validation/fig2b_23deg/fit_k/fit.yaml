# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 453e4367504f-dirty)"
case: "cases/fig2b_theta23.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  segregation.k: {value: 2.3359296, ci95: [2.1380209, 2.5338383], se: 0.098482882, start: 1.5, determined: true, at_limit: false}
A: {value: 1.5231485}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.036366496, u: 0.16020896}
rms_after: {f_L: 0.020600967, u: 0.17998684}
notes:
  - "2 window(s) at the end left out (not a whole block)"
  - "A is not fitted: none of the free keys enters it (Eq. 7)"
