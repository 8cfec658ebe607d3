#include "segrheo/analytic/steady_velocity.hpp"

#include <cmath>

#include "segrheo/analytic/quadrature.hpp"

namespace segrheo {

SteadyVelocity::SteadyVelocity(double inertial_number, double packing_fraction, double cos_theta,
                               double height, double base_slip)
    : i_(inertial_number),
      phi_(packing_fraction),
      h_(height),
      u0_(base_slip),
      c_(inertial_number * std::sqrt(packing_fraction * cos_theta)) {}

double SteadyVelocity::shear_rate(double y, double diameter) const {
  const double depth = h_ - y;
  return depth > 0.0 ? c_ * std::sqrt(depth) / diameter : 0.0;
}

double SteadyVelocity::increment(double y_a, double y_b,
                                 const std::function<double(double)>& diameter, int panels) const {
  if (!(y_b > y_a)) return 0.0;
  // int_{ya}^{yb} C sqrt(h - y)/d(y) dy = int_{sb}^{sa} 2 C s^2 / d(h - s^2) ds, s = sqrt(h - y).
  auto integrand = [&](double s) { return 2.0 * c_ * s * s / diameter(h_ - s * s); };
  const double s_a = std::sqrt(std::max(h_ - y_a, 0.0));
  const double s_b = std::sqrt(std::max(h_ - y_b, 0.0));
  return gauss_legendre(integrand, s_b, s_a, panels);
}

std::vector<double> SteadyVelocity::velocity(const std::vector<double>& ys,
                                             const std::function<double(double)>& diameter,
                                             int panels_per_interval) const {
  std::vector<double> u(ys.size());
  double y_prev = 0.0;
  double u_prev = u0_;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    u_prev += increment(y_prev, ys[i], diameter, panels_per_interval);
    u[i] = u_prev;
    y_prev = ys[i];
  }
  return u;
}

}  // namespace segrheo
