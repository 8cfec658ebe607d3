# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig3a_fT080.yaml"
reference: "validation_data/dem_mixture_fig3a_fT080/run"
points: 50
converged: true   # ftol
condition: 25.813901   # of the scaled J^T J
parameters:
  segregation.k: {value: -0.85124188, ci95: [-0.95297166, -0.74951211], se: 0.050595859, start: 1.5, determined: true, at_limit: false}
  diffusion.b: {value: 0.0063026815, ci95: [0.005014748, 0.0075906149], se: 0.00064056071, start: 0.046643112, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.9254]
  - [0.9254, 1]
A: {value: 10.505735, ci95: [8.3588028, 12.652667]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.08260631, u: 0.34398906}
rms_after: {f_L: 0.041934837, u: 0.37978311}
notes:
  - "2 window(s) at the end left out (not a whole block)"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
