# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit 7fd13b9a4ba3-dirty)"
case: "cases/fig3b_fT020.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # ftol
condition: 1   # of the scaled J^T J
parameters:
  rheology.I_0: {value: 0.8759314, ci95: [0.84904175, 0.90282105], se: 0.01355177, start: 0.84655616, determined: true, at_limit: false}
A: {value: 1.7943545, ci95: [1.7915635, 1.7971456]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.10346642, u: 0.24533228}
rms_after: {f_L: 0.10357988, u: 0.054158908}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
