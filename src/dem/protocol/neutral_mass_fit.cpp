#include "segrheo/dem/protocol/neutral_mass_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

namespace segrheo::dem {
namespace {

constexpr double kZ975 = 1.959963984540054;

}  // namespace

double student_t_975(int dof) {
  static constexpr std::array<double, 30> kTable{
      12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004,
      2.262157,  2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905,
      2.109816,  2.100922, 2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899,
      2.059539,  2.055529, 2.051831, 2.048407, 2.045230, 2.042272};
  if (dof < 1) throw std::invalid_argument("student_t_975: dof must be >= 1");
  if (dof <= 30) return kTable[static_cast<std::size_t>(dof - 1)];
  const double z = kZ975, n = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4.0 * n) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n);
}

NeutralMassFit fit_neutral_mass(std::span<const NeutralMassPoint> points, double incline,
                                double g) {
  if (points.size() < 2) throw std::invalid_argument("fit_neutral_mass: fewer than two points");
  std::set<double> masses;
  std::size_t with_sigma = 0;
  for (const auto& p : points) {
    if (!std::isfinite(p.mass) || !std::isfinite(p.x) || !std::isfinite(p.sigma_x) ||
        p.sigma_x < 0.0) {
      throw std::invalid_argument("fit_neutral_mass: non-finite point or negative sigma");
    }
    masses.insert(p.mass);
    if (p.sigma_x > 0.0) ++with_sigma;
  }
  if (masses.size() < 2) throw std::invalid_argument("fit_neutral_mass: one mass only");
  if (with_sigma != 0 && with_sigma != points.size()) {
    throw std::invalid_argument("fit_neutral_mass: some points have an error and some do not");
  }
  NeutralMassFit fit;
  fit.weighted = with_sigma != 0;
  const auto n = static_cast<int>(points.size());
  fit.dof = n - 2;

  // Weighted normal equations of x = a + beta m (NM1), centred on the weighted mean mass for
  // conditioning.
  double sw = 0.0, swm = 0.0, swx = 0.0;
  for (const auto& p : points) {
    const double w = fit.weighted ? 1.0 / (p.sigma_x * p.sigma_x) : 1.0;
    sw += w;
    swm += w * p.mass;
    swx += w * p.x;
  }
  const double m_bar = swm / sw, x_bar = swx / sw;
  double smm = 0.0, smx = 0.0;
  for (const auto& p : points) {
    const double w = fit.weighted ? 1.0 / (p.sigma_x * p.sigma_x) : 1.0;
    smm += w * (p.mass - m_bar) * (p.mass - m_bar);
    smx += w * (p.mass - m_bar) * (p.x - x_bar);
  }
  fit.slope = smx / smm;
  fit.intercept = x_bar - fit.slope * m_bar;
  for (const auto& p : points) {
    const double w = fit.weighted ? 1.0 / (p.sigma_x * p.sigma_x) : 1.0;
    const double r = p.x - fit.intercept - fit.slope * p.mass;
    fit.chi2 += w * r * r;
  }
  double scale = 1.0;
  if (fit.weighted) {
    if (fit.dof > 0) scale = std::max(1.0, fit.chi2 / fit.dof);
    // Scatter beyond the stated errors is estimated from the residuals: then Student's t.
    fit.quantile = scale > 1.0 ? student_t_975(fit.dof) : kZ975;
  } else if (fit.dof < 1) {
    // Two points and no errors: the line is exact and says nothing about its own uncertainty.
    fit.neutral_mass = -fit.intercept / fit.slope;
    fit.drag = -g * std::cos(incline) / (std::numbers::pi * fit.slope);
    const double inf = std::numeric_limits<double>::infinity();
    fit.neutral_mass_bounded = fit.drag_bounded = false;
    fit.neutral_mass_low = fit.drag_low = -inf;
    fit.neutral_mass_high = fit.drag_high = inf;
    return fit;
  } else {
    scale = fit.chi2 / fit.dof;
    fit.quantile = student_t_975(fit.dof);
  }
  // Covariance of (a, beta) from the centred form: var(beta) = 1/smm, var(x_bar) = 1/sw.
  fit.var_slope = scale / smm;
  fit.var_intercept = scale * (1.0 / sw + m_bar * m_bar / smm);
  fit.cov = -scale * m_bar / smm;

  const double q = fit.quantile, q2 = q * q;
  const double a = fit.intercept, b = fit.slope;
  fit.neutral_mass = -a / b;  // (NM2)
  // Fieller: (b^2 - q^2 Vbb) m^2 + 2 (a b - q^2 Vab) m + (a^2 - q^2 Vaa) <= 0.
  const double qa = b * b - q2 * fit.var_slope;
  const double qb = 2.0 * (a * b - q2 * fit.cov);
  // qb^2 - 4 qa qc expanded, so that the a^2 b^2 terms cancel exactly rather than in round-off:
  // 4 q^2 (a^2 Vbb - 2 a b Vab + b^2 Vaa) + 4 q^4 (Vab^2 - Vaa Vbb).
  const double disc =
      4.0 * q2 * (a * a * fit.var_slope - 2.0 * a * b * fit.cov + b * b * fit.var_intercept) +
      4.0 * q2 * q2 * (fit.cov * fit.cov - fit.var_intercept * fit.var_slope);
  const double inf = std::numeric_limits<double>::infinity();
  if (qa > 0.0 && disc >= 0.0) {
    const double root = std::sqrt(disc);
    fit.neutral_mass_low = (-qb - root) / (2.0 * qa);
    fit.neutral_mass_high = (-qb + root) / (2.0 * qa);
  } else {
    fit.neutral_mass_bounded = false;
    fit.neutral_mass_low = -inf;
    fit.neutral_mass_high = inf;
  }
  const double gc = g * std::cos(incline);
  fit.drag = -gc / (std::numbers::pi * b);  // (NM2)
  const double half = q * std::sqrt(fit.var_slope);
  const double b_low = b - half, b_high = b + half;
  if (b_low * b_high > 0.0) {
    const double c1 = -gc / (std::numbers::pi * b_low), c2 = -gc / (std::numbers::pi * b_high);
    fit.drag_low = std::min(c1, c2);
    fit.drag_high = std::max(c1, c2);
  } else {
    fit.drag_bounded = false;
    fit.drag_low = -inf;
    fit.drag_high = inf;
  }
  return fit;
}

}  // namespace segrheo::dem
