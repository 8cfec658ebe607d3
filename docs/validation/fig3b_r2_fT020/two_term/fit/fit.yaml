# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3b_r2_fT020/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # xtol
condition: 388.46988   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.13099207, ci95: [0.11024823, 0.1517359], se: 0.01031706, start: 0.05, determined: true, at_limit: true}
  segregation.quadratic_coefficient: {value: -0.13099207, ci95: [-0.15426599, -0.10771815], se: 0.011575411, start: 0.05, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.9949]
  - [-0.9949, 1]
rms_before: {f_L: 0.10758914, u: 0.26611078}
rms_after: {f_L: 0.045380232, u: 0.46457039}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.linear_coefficient = 0.130992 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.quadratic_coefficient = -0.130992 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.linear_coefficient and segregation.quadratic_coefficient are hardly separable by these data (correlation -0.9949)"
