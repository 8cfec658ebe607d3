# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit ae6931c6bc44)"
case: "cases/ternary_gray_thornton.yaml"
reference: "validation_data/dem_mixture_ternary/run"
points: 50
converged: true   # ftol
condition: 17.033803   # of the scaled J^T J
parameters:
  "segregation.pairs[0].segregation_speed": {value: 0.019174877, ci95: [0.01681753, 0.021532224], se: 0.0011877461, start: 0.0144, determined: true, at_limit: false}
  "segregation.pairs[1].segregation_speed": {value: 0.0026832254, ci95: [-0.006325392, 0.011691843], se: 0.0045389793, start: 0.0148, determined: true, at_limit: false}
  "segregation.pairs[2].segregation_speed": {value: 0.017501607, ci95: [0.014908317, 0.020094897], se: 0.0013066255, start: 0.01, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.4752, 0.3097]
  - [-0.4752, 1, -0.8583]
  - [0.3097, -0.8583, 1]
rms_before: {f_L: 0.092905164, u: 0.49206872}
rms_after: {f_L: 0.054033957, u: 0.52673378}
notes:
  - "averaged from t = 4377, where the separation of the species 1 and 2 by size has made 98% of its approach (the largest and the smallest species' at t = 2325)"
  - "1 window(s) at the end left out (not a whole block)"
  - "only 6 blocks of 100: the standard errors are not checked against longer blocks (SA4) and may understate a slowly fluctuating flow's"
  - "the reference's surface (25.76 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "fitted on the shares of 2 of the 3 species in every bin (all but small, which the others fix)"
