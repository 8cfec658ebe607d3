# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 7fd13b9a4ba3-dirty)"
case: "docs/validation/fig3b_r2_fT020/two_term/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # xtol
condition: 388.5838   # of the scaled J^T J
parameters:
  segregation.linear_coefficient: {value: 0.13066856, ci95: [0.10983637, 0.15150075], se: 0.010361003, start: 0.05, determined: true, at_limit: true}
  segregation.quadratic_coefficient: {value: -0.13066856, ci95: [-0.1540476, -0.10728953], se: 0.01162769, start: 0.05, determined: true, at_limit: true}
rms_before: {f_L: 0.10735853, u: 0.26643369}
rms_after: {f_L: 0.045585122, u: 0.46538298}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.linear_coefficient = 0.130669 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.quadratic_coefficient = -0.130669 sits at the edge of the values the case accepts (a step of 5e-05 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
  - "segregation.linear_coefficient and segregation.quadratic_coefficient are hardly separable by these data (correlation -0.9949)"
