#include "segrheo/analytic/quadrature.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace segrheo {

namespace {

// The tanh-sinh nodes on [-1, 1], by level: level 0 holds t = 0, +-1, .., +-4 (step 1); level l
// the new nodes t = +-step, +-3 step, .. <= 4 of step 2^-l. For each, the weight
// (pi/2) cosh(t) / cosh(u)^2 and the distances to the ends 2 / (1 + e^{-2u}) and 2 / (1 + e^{2u})
// (free of cancellation), u = (pi/2) sinh(t): the same for every integral.
struct TanhSinhNode {
  double weight, from_a, to_b;
};

// Levels 0..8 (2,049 nodes, tens of microseconds to make) are tabulated; finer ones, which
// smooth integrands never reach, are computed when asked for.
constexpr int kMaxTabulatedLevel = 8;
constexpr double kTMax = 4.0;  // beyond, the weights are below 1e-37 of the centre weight

TanhSinhNode node_at(double t) {
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  const double u = kHalfPi * std::sinh(t);
  const double cu = std::cosh(u);
  return {kHalfPi * std::cosh(t) / (cu * cu), 2.0 / (1.0 + std::exp(-2.0 * u)),
          2.0 / (1.0 + std::exp(2.0 * u))};
}

std::vector<TanhSinhNode> level_nodes(int level) {
  std::vector<TanhSinhNode> out;
  if (level == 0) {
    out.push_back(node_at(0.0));
    for (double t = 1.0; t <= kTMax; t += 1.0) {
      out.push_back(node_at(t));
      out.push_back(node_at(-t));
    }
    return out;
  }
  const double step = std::ldexp(1.0, -level);
  for (double t = step; t <= kTMax; t += 2.0 * step) {
    out.push_back(node_at(t));
    out.push_back(node_at(-t));
  }
  return out;
}

const std::vector<std::vector<TanhSinhNode>>& tabulated_levels() {
  static const std::vector<std::vector<TanhSinhNode>> levels = [] {
    std::vector<std::vector<TanhSinhNode>> out;
    for (int level = 0; level <= kMaxTabulatedLevel; ++level) out.push_back(level_nodes(level));
    return out;
  }();
  return levels;
}

}  // namespace

QuadratureResult tanh_sinh(const EndpointIntegrand& g, double a, double b, double rel_tol,
                           double abs_tol, int max_level) {
  const double half = 0.5 * (b - a);
  const auto& tabulated = tabulated_levels();
  QuadratureResult out;
  std::vector<TanhSinhNode> finer;
  auto level_sum = [&](int level) {
    if (level > kMaxTabulatedLevel) finer = level_nodes(level);
    const auto& nodes =
        level > kMaxTabulatedLevel ? finer : tabulated[static_cast<std::size_t>(level)];
    double sum = 0.0;
    for (const TanhSinhNode& n : nodes) {
      ++out.evaluations;
      const double from_a = half * n.from_a, to_b = half * n.to_b;
      const double weight = half * n.weight;
      if (weight == 0.0 || from_a <= 0.0 || to_b <= 0.0) continue;
      // x from the nearer end, as the distances themselves.
      const double x = from_a < to_b ? a + from_a : b - to_b;
      sum += weight * g(x, from_a, to_b);
    }
    return sum;
  };
  double step = 1.0;
  double sum = level_sum(0);
  double estimate = step * sum;
  for (int level = 1; level <= max_level; ++level) {
    step *= 0.5;
    sum += level_sum(level);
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
