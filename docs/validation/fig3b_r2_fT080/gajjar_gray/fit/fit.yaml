# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 6d4c309e4013-dirty)"
case: "docs/validation/fig3b_r2_fT080/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # xtol
condition: 31.78588   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.016712438, ci95: [0.0096047588, 0.023820118], se: 0.0035350432, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 1.0387437e-10, ci95: [-1.0624047, 1.0624047], se: 0.52839277, start: 0.5, determined: true, at_limit: true}
rms_before: {f_L: 0.072754917, u: 0.42903999}
rms_after: {f_L: 0.069459915, u: 0.43189076}
notes:
  - "3 window(s) at the end left out (not a whole block)"
  - "segregation.asymmetry = 1.03874e-10 sits at the edge of the values the case accepts (a step of 0.0005 beyond it is refused): the data push it to that limit, so the model's best is outside its range; the interval is from a one-sided difference and may reach past the limit"
