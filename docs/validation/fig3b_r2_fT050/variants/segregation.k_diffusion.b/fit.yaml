# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 897c913778c2-dirty)"
case: "cases/fig3b_fT050.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f05/run"
points: 50
converged: true   # ftol
condition: 293.7909   # of the scaled J^T J
parameters:
  segregation.k: {value: 6.6073335, ci95: [0.016663467, 13.198004], se: 3.2779057, start: 2, determined: true}
  diffusion.b: {value: 0.22270908, ci95: [0.063173738, 0.38224443], se: 0.079345773, start: 0.048190215, determined: true}
A: {value: 0.48060853, ci95: [0.13632957, 0.8248875]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.13190896, u: 0.77092333}
rms_after: {f_L: 0.043225057, u: 0.42252787}
notes:
  - "1 window(s) at the end left out (not a whole block)"
  - "segregation.k and diffusion.b are hardly separable by these data (correlation 0.9932)"
