# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig3b_fT050.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f05/run"
points: 50
converged: true   # ftol
condition: 293.79098   # of the scaled J^T J
parameters:
  segregation.k: {value: 6.6073352, ci95: [0.016662961, 13.198007], se: 3.2779067, start: 2, determined: true, at_limit: false}
  diffusion.b: {value: 0.17256882, ci95: [0.048950916, 0.29618673], se: 0.061482039, start: 0.046300194, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9932]
  - [0.9932, 1]
A: {value: 0.48060844, ci95: [0.13632949, 0.8248874]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.1070044, u: 0.69937746}
rms_after: {f_L: 0.043225057, u: 0.42252787}
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "segregation.k and diffusion.b are hardly separable by these data (correlation 0.9932)"
