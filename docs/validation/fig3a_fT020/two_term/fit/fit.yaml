# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3a_fT020/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3a_fT020/run"
points: 50
converged: true   # xtol
condition: 401.73273   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.077806267, ci95: [0.063081329, 0.092531206], se: 0.0073235285, start: 0.05, determined: true, at_limit: true}
  segregation.quadratic_coefficient: {value: -0.077806267, ci95: [-0.095002028, -0.060610507], se: 0.0085524054, start: 0.05, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, -0.995]
  - [-0.995, 1]
rms_before: {f_L: 0.14326804, u: 0.079671995}
rms_after: {f_L: 0.051609729, u: 0.21052359}
notes:
  - "the run has not made 98% of its fitted approach to the plateau (made 96.7%); averaged over its last half, which is not shown steady"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.linear_coefficient = 0.0778063 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.quadratic_coefficient = -0.0778063 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.linear_coefficient and segregation.quadratic_coefficient are hardly separable by these data (correlation -0.995)"
