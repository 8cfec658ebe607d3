# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig2b_theta29.yaml"
reference: "validation_data/dem_mixture_fig2b_29deg/run"
points: 50
converged: true   # ftol
condition: 124.72829   # of the scaled J^T J
parameters:
  segregation.k: {value: 0.76397751, ci95: [-1.0374329, 2.5653879], se: 0.89594128, start: 1.5, determined: true, at_limit: false}
  diffusion.b: {value: 0.068129127, ci95: [0.023632776, 0.11262548], se: 0.022130503, start: 0.046643112, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9841]
  - [0.9841, 1]
A: {value: 0.87721155, ci95: [0.30428873, 1.4501344]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.11887604, u: 1.1334888}
rms_after: {f_L: 0.063277814, u: 1.5292822}
notes:
  - "3 window(s) at the end left out (not a whole block)"
  - "the reference's surface (28.06 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
