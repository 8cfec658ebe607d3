// SteadyVelocity: the steady velocity profile of a fully developed chute flow from the momentum
// balance and a mu(I) rheology (docs/theory.md, "Steady momentum balance"):
//   tau = rho g sin(theta)(h - y),  P = rho g cos(theta)(h - y)  =>  mu(I) = tan(theta),
// so I and phi = phi(I) are uniform, and with I = gammadot d / sqrt(P / rho_p)
//   gammadot(y) = I sqrt(phi g cos(theta) (h - y)) / d(y),   u(y) = u(0) + int_0^y gammadot.
// d(y) is the mixture diameter of the inertial number at the local composition.
// The integral is taken in s = sqrt(h - y), where the integrand 2 C s^2 / d(h - s^2) has no
// square-root singularity at the surface; for uniform d it is exact (Bagnold's profile
// u = u(0) + (2/3)(C/d)(h^{3/2} - (h - y)^{3/2}), C = I sqrt(phi g cos theta)).
#pragma once

#include <functional>
#include <vector>

namespace segrheo {

class SteadyVelocity {
 public:
  SteadyVelocity(double inertial_number, double packing_fraction, double cos_theta, double height,
                 double base_slip);

  // gammadot at height y where the mixture diameter is d (0 at y = h).
  [[nodiscard]] double shear_rate(double y, double diameter) const;
  // u at the heights ys (ascending, within [0, h]); diameter(y) gives d at any height.
  [[nodiscard]] std::vector<double> velocity(const std::vector<double>& ys,
                                             const std::function<double(double)>& diameter,
                                             int panels_per_interval = 4) const;
  // u(y_b) - u(y_a), 0 <= y_a <= y_b <= h.
  [[nodiscard]] double increment(double y_a, double y_b,
                                 const std::function<double(double)>& diameter,
                                 int panels = 4) const;
  // C = I sqrt(phi g cos theta), so that gammadot = C sqrt(h - y) / d.
  [[nodiscard]] double shear_constant() const { return c_; }

  [[nodiscard]] double inertial_number() const { return i_; }
  [[nodiscard]] double packing_fraction() const { return phi_; }

 private:
  double i_, phi_, h_, u0_;
  double c_;  // I sqrt(phi g cos theta)
};

}  // namespace segrheo
