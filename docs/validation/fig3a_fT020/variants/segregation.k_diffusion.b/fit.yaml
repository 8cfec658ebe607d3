# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).
# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.
# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).
written_by: "segrheo 0.1.0 (commit c6a01024069d)"
case: "cases/fig3a_fT020.yaml"
reference: "validation_data/dem_mixture_fig3a_fT020/run"
points: 50
converged: true   # ftol
condition: 199.22657   # of the scaled J^T J
parameters:
  segregation.k: {value: 9.2034381, ci95: [2.0406219, 16.366254], se: 3.5624657, start: 1.5, determined: true, at_limit: false}
  diffusion.b: {value: 0.18841047, ci95: [0.089595516, 0.28722543], se: 0.049146158, start: 0.046643112, determined: true, at_limit: false}
correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; null: a key not determined
  - [1, 0.99]
  - [0.99, 1]
A: {value: 0.3514364, ci95: [0.16711982, 0.53575299]}   # Eq. 7's segregation number at the fit
rms_before: {f_L: 0.085727354, u: 0.11125603}
rms_after: {f_L: 0.03776547, u: 0.21274232}
notes:
  - "the run has not made 98% of its fitted approach to the plateau (made 96.7%); averaged over its last half, which is not shown steady"
  - "the reference's surface (26.14 d_S) differs from the layer height h = 25 by more than 3% (--height-from reference uses it)"
  - "segregation.k and diffusion.b are hardly separable by these data (correlation 0.99)"
