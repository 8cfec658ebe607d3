#include "segrheo/fv/pair_exchange_flux.hpp"

namespace segrheo {

double pair_exchange_flux(double p_a, double q_a, double p_b, double q_b, double speed,
                          const FaceState& face) {
  // No shear, no diffusion: pure donor-acceptor advection.
  if (!(face.diffusivity > 0.0)) return speed > 0.0 ? speed * p_a * q_b : speed * p_b * q_a;
  const double pe = speed * face.dy / face.diffusivity;
  const double bp = bernoulli(pe);  // B(-x) = B(x) + x
  return face.diffusivity / face.dy * ((bp + pe) * p_a * q_b - bp * p_b * q_a);
}

PairFluxSensitivity pair_exchange_flux_sensitivity(double p_a, double q_a, double p_b, double q_b,
                                                   double speed, const FaceState& face) {
  PairFluxSensitivity s;
  if (!(face.diffusivity > 0.0)) {
    const bool up = speed > 0.0;
    s.flux = up ? speed * p_a * q_b : speed * p_b * q_a;
    s.p_a = up ? speed * q_b : 0.0;
    s.q_b = up ? speed * p_a : 0.0;
    s.p_b = up ? 0.0 : speed * q_a;
    s.q_a = up ? 0.0 : speed * p_b;
    s.speed = up ? p_a * q_b : p_b * q_a;
    return s;
  }
  const double k = face.diffusivity / face.dy;
  const double pe = speed * face.dy / face.diffusivity;
  const auto [bp, dbp] = bernoulli_with_derivative(pe);
  const double up = p_a * q_b, down = p_b * q_a;
  s.flux = k * ((bp + pe) * up - bp * down);
  s.p_a = k * (bp + pe) * q_b;
  s.q_b = k * (bp + pe) * p_a;
  s.p_b = -k * bp * q_a;
  s.q_a = -k * bp * p_b;
  s.speed = (dbp + 1.0) * up - dbp * down;  // dG/dPe * dPe/ds = k dG/dPe dy / D
  return s;
}

}  // namespace segrheo
