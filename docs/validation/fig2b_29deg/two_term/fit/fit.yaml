# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig2b_29deg/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig2b_29deg/run"
points: 50
converged: true   # xtol
condition: 99.158599   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.022815163, ci95: [0.01605312, 0.029577206], se: 0.0033631389, start: 0.05, determined: true, at_limit: true}
  segregation.quadratic_coefficient: {value: -0.022815163, ci95: [-0.034223497, -0.011406829], se: 0.0056739972, start: 0.05, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.98]
  - [-0.98, 1]
rms_before: {f_L: 0.27046659, u: 0.62445849}
rms_after: {f_L: 0.075337756, u: 1.5432404}
notes:
  - "3 window(s) at the end left out (not a whole block)"
  - "the reference's surface (28.06 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.linear_coefficient = 0.0228152 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.quadratic_coefficient = -0.0228152 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
