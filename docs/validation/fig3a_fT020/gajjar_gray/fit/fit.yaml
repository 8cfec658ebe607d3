# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3a_fT020/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3a_fT020/run"
points: 50
converged: true   # xtol
condition: 12.717915   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.074538821, ci95: [0.062791767, 0.086285875], se: 0.0058424614, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 1, ci95: [0.96976599, 1.030234], se: 0.015037048, start: 0.5, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.8542]
  - [0.8542, 1]
rms_before: {f_L: 0.10465444, u: 0.21946912}
rms_after: {f_L: 0.039352444, u: 0.21156568}
notes:
  - "the run has not made 98% of its fitted approach to the plateau (made 96.7%); averaged over its last half, which is not shown steady"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.asymmetry = 1 sits at the edge of the values the case accepts (a step of 0.0005 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
