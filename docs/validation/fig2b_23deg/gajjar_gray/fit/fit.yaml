# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig2b_23deg/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig2b_23deg/run"
points: 50
converged: true   # ftol
condition: 15.445416   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.03466532, ci95: [0.031658568, 0.037672072], se: 0.0014954245, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 0.78734097, ci95: [0.72824304, 0.8464389], se: 0.029392675, start: 0.5, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.8784]
  - [0.8784, 1]
rms_before: {f_L: 0.05234817, u: 0.14935145}
rms_after: {f_L: 0.020676025, u: 0.17930113}
notes:
  - "2 window(s) at the end left out (not a whole block)"
