// The face flux of a pairwise exchange between two species p and q of a mixture: p drifts
// upwards through q with speed s (negative: downwards), and the two interdiffuse with D,
//   G = f_p f_q s - D (f_q df_p/dy - f_p df_q/dy),
// the Maxwell-Stefan-like form of a pair's share of the transport (docs/theory.md, "Mixtures of N
// species"). By exponential fitting of the ratio f_p / f_q across the face (Scharfetter-Gummel),
//   G = (D/dy) [B(-Pe) p_a q_b - B(Pe) p_b q_a],   Pe = s dy / D,   B(x) = x / (e^x - 1),
// a the cell below, b the cell above: the flux of p up through the face is proportional to p
// below and q above, and the flux down to p above and q below. So
//   - exchanging p and q swaps the sign exactly (G_qp = -G_pq): summed over the pairs, the
//     species' fluxes cancel on every face, and the fractions keep summing to 1;
//   - a species leaves a cell only in proportion to its own fraction there: no fraction turns
//     negative, hence none exceeds 1;
//   - at steady state G = 0 reads ln((p_b/q_b)/(p_a/q_a)) = Pe, the midpoint rule for
//     d ln(f_p/f_q)/dy = s/D; for two species (q = 1 - p) it is the binary balance f v_L = D df/dy.
#pragma once

#include "segrheo/fv/face_flux.hpp"

namespace segrheo {

// G and its derivatives in the four cell values and in s (at fixed D), for Jacobians.
struct PairFluxSensitivity {
  double flux = 0.0;
  double p_a = 0.0, q_a = 0.0, p_b = 0.0, q_b = 0.0;
  double speed = 0.0;
};

double pair_exchange_flux(double p_a, double q_a, double p_b, double q_b, double speed,
                          const FaceState& face);
PairFluxSensitivity pair_exchange_flux_sensitivity(double p_a, double q_a, double p_b, double q_b,
                                                   double speed, const FaceState& face);

}  // namespace segrheo
