#include "segrheo/analytic/quadrature.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace segrheo {

QuadratureResult tanh_sinh(const EndpointIntegrand& g, double a, double b, double rel_tol,
                           double abs_tol, int max_level) {
  const double half = 0.5 * (b - a);
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  // Beyond t_max the weights are below 1e-37 of the centre weight: negligible for integrands
  // that are at worst algebraically singular at the ends.
  constexpr double kTMax = 4.0;
  QuadratureResult out;
  auto node = [&](double t) {
    const double u = kHalfPi * std::sinh(t);
    const double cu = std::cosh(u);
    const double weight = half * kHalfPi * std::cosh(t) / (cu * cu);
    // Distances to the ends, free of cancellation: b - x = 2 half / (1 + e^{2u}).
    const double to_b = 2.0 * half / (1.0 + std::exp(2.0 * u));
    const double from_a = 2.0 * half / (1.0 + std::exp(-2.0 * u));
    const double x = (u < 0.0) ? a + from_a : b - to_b;
    ++out.evaluations;
    if (weight == 0.0 || from_a <= 0.0 || to_b <= 0.0) return 0.0;
    return weight * g(x, from_a, to_b);
  };
  double step = 1.0;
  double sum = node(0.0);
  for (double t = step; t <= kTMax; t += step) sum += node(t) + node(-t);
  double estimate = step * sum;
  for (int level = 1; level <= max_level; ++level) {
    step *= 0.5;
    for (double t = step; t <= kTMax; t += 2.0 * step) sum += node(t) + node(-t);
    const double next = step * sum;
    out.error_estimate = std::abs(next - estimate);
    estimate = next;
    if (level >= 3 &&
        (out.error_estimate <= rel_tol * std::abs(estimate) || out.error_estimate <= abs_tol))
      break;
  }
  out.value = estimate;
  return out;
}

double gauss_legendre(const std::function<double(double)>& g, double a, double b, int panels,
                      int n) {
  static constexpr std::array<double, 2> kX4{0.3399810435848563, 0.8611363115940526};
  static constexpr std::array<double, 2> kW4{0.6521451548625461, 0.3478548451374538};
  static constexpr std::array<double, 4> kX8{0.1834346424956498, 0.5255324099163290,
                                             0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<double, 4> kW8{0.3626837833783620, 0.3137066458778873,
                                             0.2223810344533745, 0.1012285362903763};
  if (n != 4 && n != 8) throw std::invalid_argument("gauss_legendre: n must be 4 or 8");
  const double* xs = n == 4 ? kX4.data() : kX8.data();
  const double* ws = n == 4 ? kW4.data() : kW8.data();
  const double width = (b - a) / panels;
  double total = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width;
    const double hw = 0.5 * width;
    for (int i = 0; i < n / 2; ++i)
      total += ws[i] * hw * (g(mid - hw * xs[i]) + g(mid + hw * xs[i]));
  }
  return total;
}

}  // namespace segrheo
