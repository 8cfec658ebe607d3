# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig2b_29deg/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig2b_29deg/run"
points: 50
converged: true   # ftol and xtol
condition: 18.095723   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.017835012, ci95: [0.012832512, 0.022837511], se: 0.0024880204, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 1, ci95: [0.78879347, 1.2112065], se: 0.10504472, start: 0.5, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.8953]
  - [0.8953, 1]
rms_before: {f_L: 0.13219292, u: 1.0695761}
rms_after: {f_L: 0.069461172, u: 1.5394486}
notes:
  - "3 window(s) at the end left out (not a whole block)"
  - "the reference's surface (28.06 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.asymmetry = 1 sits at the edge of the values the case accepts (a step of 0.0005 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
