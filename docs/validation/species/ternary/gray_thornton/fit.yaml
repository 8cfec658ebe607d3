# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/ternary_gray_thornton.yaml"
reference: "validation_data/dem_mixture_ternary/run"
points: 50
converged: true   # xtol
condition: 16.508309   # of the scaled J^T J
parameters:
  "segregation.pairs[0].segregation_speed": {value: 0.021276888, ci95: [0.01853666, 0.024017115], se: 0.0013806599, start: 0.0144, determined: true, at_limit: false}
  "segregation.pairs[1].segregation_speed": {value: 4.4941287e-12, ci95: [-0.0080589551, 0.0080589551], se: 0.0040604933, start: 0.0148, determined: true, at_limit: true}
  "segregation.pairs[2].segregation_speed": {value: 0.016649029, ci95: [0.013911444, 0.019386613], se: 0.0013793282, start: 0.01, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.201, 0.06404]
  - [-0.201, 1, -0.8687]
  - [0.06404, -0.8687, 1]
rms_before: {f_L: 0.10204989, u: 0.5411751}
rms_after: {f_L: 0.070055454, u: 0.55028106}
notes:
  - "4 window(s) at the end left out (not a whole block)"
  - "fitted on the shares of 2 of the 3 species in every bin (all but small, which the others fix)"
  - "segregation.pairs[1].segregation_speed = 4.49413e-12 sits at the edge of the values the case accepts (a step of 1.48e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
