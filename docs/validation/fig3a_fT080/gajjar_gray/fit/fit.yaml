# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "docs/validation/fig3a_fT080/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3a_fT080/run"
points: 50
converged: true   # xtol
condition: 32.652947   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.015530707, ci95: [0.010241004, 0.02082041], se: 0.0026308628, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 1.6472199e-10, ci95: [-0.88245321, 0.88245321], se: 0.43889291, start: 0.5, determined: true, at_limit: true}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9406]
  - [0.9406, 1]
rms_before: {f_L: 0.062152103, u: 0.39954542}
rms_after: {f_L: 0.055419427, u: 0.38846769}
notes:
  - "2 window(s) at the end left out (not a whole block)"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.asymmetry = 1.64722e-10 sits at the edge of the values the case accepts (a step of 0.0005 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
