# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig2a_quadratic.yaml"
reference: "validation_data/dem_mixture_fig2a/run"
points: 50
converged: true   # ftol
condition: 91.474249   # of the scaled J^T J
parameters:
  segregation.k: {value: 1.9079155, ci95: [0.65335219, 3.1624787], se: 0.62396388, start: 1.5, determined: true, at_limit: false}
  diffusion.b: {value: 0.0541523, ci95: [0.038213958, 0.070090641], se: 0.0079270208, start: 0.046643112, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9784]
  - [0.9784, 1]
A: {value: 1.2227422, ci95: [0.86285909, 1.5826252]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.034068276, u: 0.40045126}
rms_after: {f_L: 0.03285414, u: 0.38763032}
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "the reference's surface (25.96 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
