# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig3b_fT020.yaml"
reference: "validation_data/dem_mixture_fig3b_r2_f02/run"
points: 50
converged: true   # ftol
condition: 100.78871   # of the scaled J^T J
parameters:
  segregation.k: {value: 7.9940799, ci95: [3.0942518, 12.893908], se: 2.4369562, start: 2, determined: true, at_limit: false}
  diffusion.b: {value: 0.23498878, ci95: [0.14201482, 0.32796273], se: 0.046241103, start: 0.046300194, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9804]
  - [0.9804, 1]
A: {value: 0.35294466, ci95: [0.21330113, 0.49258819]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.10346642, u: 0.24533228}
rms_after: {f_L: 0.036176852, u: 0.4551437}
notes:
  - "the reference's surface (25.98 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
