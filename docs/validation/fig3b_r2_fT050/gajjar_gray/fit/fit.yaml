# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3b_r2_fT050/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f05/run"
points: 50
converged: true   # ftol
condition: 13.917324   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.03141974, ci95: [0.026146525, 0.036692956], se: 0.0026226625, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 0.90781019, ci95: [0.80938809, 1.0062323], se: 0.048950768, start: 0.5, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.8659]
  - [0.8659, 1]
rms_before: {f_L: 0.055231426, u: 0.43016108}
rms_after: {f_L: 0.043181752, u: 0.41922941}
notes:
  - "1 window(s) at the end left out (not a whole block)"
