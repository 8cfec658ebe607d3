# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig3b_fT080.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # ftol
condition: 39.198178   # of the scaled J^T J
parameters:
  segregation.k: {value: -0.66911854, ci95: [-0.94248968, -0.3957474], se: 0.13596263, start: 2, determined: true, at_limit: false}
  diffusion.b: {value: 0.011530097, ci95: [0.007462327, 0.015597867], se: 0.0020231276, start: 0.046300194, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9502]
  - [0.9502, 1]
A: {value: 7.1931773, ci95: [4.6554135, 9.7309412]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.070940011, u: 0.43937759}
rms_after: {f_L: 0.061100185, u: 0.42972735}
notes:
  - "3 window(s) at the end left out (not a whole block)"
