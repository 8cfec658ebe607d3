// Quadrature rules for the closed-form solutions.
#pragma once

#include <functional>

namespace segrheo {

// The integrand of tanh_sinh: g(x, x - a, b - x). The distances to the ends are passed separately
// because near an end they are far more accurate than x - a or b - x computed from x.
using EndpointIntegrand = std::function<double(double x, double from_a, double to_b)>;

struct QuadratureResult {
  double value = 0.0;
  double error_estimate = 0.0;
  int evaluations = 0;
};

// Tanh-sinh (double-exponential) quadrature of g on [a, b] (Takahasi & Mori 1974): converges
// exponentially for integrands analytic inside (a, b), including algebraic end singularities such
// as (b - x)^p, p > -1. Halves the step until two levels agree to rel_tol (or abs_tol).
QuadratureResult tanh_sinh(const EndpointIntegrand& g, double a, double b, double rel_tol = 1e-14,
                           double abs_tol = 1e-300, int max_level = 12);

// Composite n-point Gauss-Legendre on [a, b] with `panels` equal panels; n in {4, 8}.
double gauss_legendre(const std::function<double(double)>& g, double a, double b, int panels,
                      int n = 8);

}  // namespace segrheo
