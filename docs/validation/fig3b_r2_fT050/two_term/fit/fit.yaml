# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3b_r2_fT050/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f05/run"
points: 50
converged: true   # xtol
condition: 83.726417   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.061263033, ci95: [0.050692472, 0.071833594], se: 0.0052573263, start: 0.05, determined: true, at_limit: true}
  segregation.quadratic_coefficient: {value: -0.061263033, ci95: [-0.075905182, -0.046620883], se: 0.0072823528, start: 0.05, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.9764]
  - [-0.9764, 1]
rms_before: {f_L: 0.16305524, u: 0.82669719}
rms_after: {f_L: 0.056435161, u: 0.40021775}
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "segregation.linear_coefficient = 0.061263 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.quadratic_coefficient = -0.061263 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
