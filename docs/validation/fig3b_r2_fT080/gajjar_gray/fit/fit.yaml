# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3b_r2_fT080/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # ftol and xtol
condition: 31.736008   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.01670683, ci95: [0.0096128406, 0.02380082], se: 0.0035282344, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 3.9901243e-11, ci95: [-1.0607685, 1.0607685], se: 0.52757897, start: 0.5, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9389]
  - [0.9389, 1]
rms_before: {f_L: 0.072756612, u: 0.42915578}
rms_after: {f_L: 0.069459482, u: 0.43193291}
notes:
  - "3 window(s) at the end left out (not a whole block)"
  - "segregation.asymmetry = 3.99012e-11 sits at the edge of the values the case accepts (a step of 0.0005 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
