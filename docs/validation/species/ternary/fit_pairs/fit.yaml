# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit ae6931c6bc44)"
case: "cases/ternary_equal_volumes.yaml"
reference: "validation_data/dem_mixture_ternary/run"
points: 50
converged: true   # ftol
condition: 8.741154   # of the scaled J^T J
parameters:
  "segregation.pairs[0].neutral_mass": {value: 5.1113121, ci95: [4.974354, 5.2482702], se: 0.069006149, start: 4.454, determined: true, at_limit: false}
  "segregation.pairs[1].neutral_mass": {value: 9.5296905, ci95: [8.8445757, 10.214805], se: 0.34519415, start: 10.88, determined: true, at_limit: false}
  "segregation.pairs[2].neutral_mass": {value: 2.9541785, ci95: [2.9011694, 3.0071876], se: 0.026708565, start: 2.876, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.1994, 0.1593]
  - [-0.1994, 1, -0.7912]
  - [0.1593, -0.7912, 1]
rms_before: {f_L: 0.030694137, u: 0.50269524}
rms_after: {f_L: 0.02589127, u: 0.5188203}
notes:
  - "averaged from t = 4377, where the separation of the species 1 and 2 by size has made 98% of its approach (the largest and the smallest species' at t = 2325)"
  - "1 window(s) at the end left out (not a whole block)"
  - "only 6 blocks of 100: the standard errors are not checked against longer blocks (SA4) and may understate a slowly fluctuating flow's"
  - "the reference's surface (25.76 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "fitted on the shares of 2 of the 3 species in every bin (all but small, which the others fix)"
