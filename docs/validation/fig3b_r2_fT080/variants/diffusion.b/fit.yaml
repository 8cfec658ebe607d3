# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 6d4c309e4013-dirty)"
case: "cases/fig3b_fT080.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f08/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  diffusion.b: {value: 0.046363003, ci95: [0.039080461, 0.053645544], se: 0.0036239213, start: 0.046300194, determined: true, at_limit: false}
A: {value: 1.788884, ci95: [1.5078919, 2.069876]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.070940011, u: 0.43937759}
rms_after: {f_L: 0.070939767, u: 0.43910748}
notes:
  - "3 window(s) at the end left out (not a whole block)"
