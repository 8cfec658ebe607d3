# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig2b_theta23.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
points: 50
converged: true   # ftol
condition: 66.591707   # of the scaled J^T J
parameters:
  segregation.k: {value: 2.1666355, ci95: [1.3734696, 2.9598014], se: 0.39448538, start: 1.5, determined: true, at_limit: false}
  diffusion.b: {value: 0.044980848, ci95: [0.037370342, 0.052591355], se: 0.0037851267, start: 0.046643112, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9704]
  - [0.9704, 1]
A: {value: 1.5794364, ci95: [1.3122043, 1.8466684]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.036366496, u: 0.16020896}
rms_after: {f_L: 0.020561179, u: 0.18033891}
notes:
  - "2 window(s) at the end left out (not a whole block)"
