# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/ternary_equal_volumes.yaml"
reference: "validation_data/dem_mixture_ternary/run"
points: 50
converged: true   # ftol
condition: 12.295614   # of the scaled J^T J
parameters:
  "segregation.pairs[0].neutral_mass": {value: 5.3638833, ci95: [5.2299425, 5.4978241], se: 0.067485898, start: 4.454, determined: true, at_limit: false}
  "segregation.pairs[1].neutral_mass": {value: 8.4146607, ci95: [7.8989627, 8.9303586], se: 0.25983369, start: 10.88, determined: true, at_limit: false}
  "segregation.pairs[2].neutral_mass": {value: 2.9937236, ci95: [2.9414432, 3.0460039], se: 0.026341385, start: 2.876, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.1511, 0.04757]
  - [-0.1511, 1, -0.8391]
  - [0.04757, -0.8391, 1]
rms_before: {f_L: 0.048377563, u: 0.55021892}
rms_after: {f_L: 0.028427685, u: 0.52240309}
notes:
  - "4 window(s) at the end left out (not a whole block)"
  - "fitted on the shares of 2 of the 3 species in every bin (all but small, which the others fix)"
