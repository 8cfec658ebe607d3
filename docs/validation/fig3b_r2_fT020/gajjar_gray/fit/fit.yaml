# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 7fd13b9a4ba3-dirty)"
case: "docs/validation/fig3b_r2_fT020/gajjar_gray/case.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # ftol
condition: 13.607341   # of the scaled J^T J
parameters:
  segregation.segregation_speed: {value: 0.083951615, ci95: [0.070364243, 0.097538987], se: 0.0067577534, start: 0.02, determined: true, at_limit: false}
  segregation.asymmetry: {value: 0.96420759, ci95: [0.92904973, 0.99936546], se: 0.017485956, start: 0.5, determined: true, at_limit: false}
rms_before: {f_L: 0.11551017, u: 0.55984232}
rms_after: {f_L: 0.03715499, u: 0.45536823}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
