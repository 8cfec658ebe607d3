#include "segrheo/dem/protocol/rheology_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace segrheo::dem {
namespace {

// (RF1) and its derivatives in (mu_s, mu_2, I_0).
double friction_law(const Eigen::Vector3d& p, double i) {
  return p(0) + (p(1) - p(0)) / (1.0 + p(2) / i);
}

Eigen::Vector3d friction_gradient(const Eigen::Vector3d& p, double i) {
  const double s = 1.0 / (1.0 + p(2) / i);
  return {1.0 - s, s, -(p(1) - p(0)) * s * s / i};
}

}  // namespace

RheologyFit fit_rheology(std::span<const RheologyPoint> points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 4) throw std::invalid_argument("fit_rheology: fewer than four points");
  for (const auto& q : points) {
    if (!(q.inertial_number > 0.0) || !std::isfinite(q.friction) ||
        !std::isfinite(q.packing_fraction)) {
      throw std::invalid_argument("fit_rheology: I must be > 0 and mu, phi finite");
    }
  }
  RheologyFit fit;
  std::vector<double> is, mus;
  for (const auto& q : points) {
    is.push_back(q.inertial_number);
    mus.push_back(q.friction);
  }
  std::vector<double> sorted = is;
  std::sort(sorted.begin(), sorted.end());
  Eigen::Vector3d p(*std::min_element(mus.begin(), mus.end()),
                    *std::max_element(mus.begin(), mus.end()) + 0.1, sorted[sorted.size() / 2]);
  const auto rss_of = [&](const Eigen::Vector3d& q) {
    double r = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double e = mus[k] - friction_law(q, is[k]);
      r += e * e;
    }
    return r;
  };
  double lambda = 1e-3, rss = rss_of(p);
  Eigen::Matrix3d jtj;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    fit.iterations = it + 1;
    jtj.setZero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Vector3d g = friction_gradient(p, is[k]);
      jtj += g * g.transpose();
      jtr += g * (mus[k] - friction_law(p, is[k]));
    }
    for (;;) {
      Eigen::Matrix3d a = jtj;
      a.diagonal() *= 1.0 + lambda;
      const Eigen::Vector3d step = a.ldlt().solve(jtr);
      Eigen::Vector3d trial = p + step;
      trial(2) = std::max(trial(2), 1e-6);  // I_0 > 0
      const double r = rss_of(trial);
      if (r <= rss) {
        converged = step.norm() <= 1e-12 * (1.0 + p.norm()) || rss - r <= 1e-15 * (1.0 + rss);
        p = trial;
        rss = r;
        lambda = std::max(lambda / 10.0, 1e-12);
        break;
      }
      lambda *= 10.0;
      if (lambda > 1e12) {
        converged = true;  // no step lowers the residual: a minimum to round-off
        break;
      }
    }
  }
  fit.friction_converged = converged && p.allFinite();
  fit.mu_s = p(0);
  fit.mu_2 = p(1);
  fit.inertial_scale = p(2);
  fit.mu_rms = std::sqrt(rss / static_cast<double>(n));
  if (fit.friction_converged) {
    // J^T J at the final parameters (the loop's is from the start of its last iteration).
    jtj.setZero();
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Vector3d g = friction_gradient(p, is[k]);
      jtj += g * g.transpose();
    }
    const double s2 = n > 3 ? rss / static_cast<double>(n - 3) : 0.0;
    const Eigen::Matrix3d cov = s2 * jtj.inverse();
    fit.mu_s_error = std::sqrt(std::max(0.0, cov(0, 0)));
    fit.mu_2_error = std::sqrt(std::max(0.0, cov(1, 1)));
    fit.inertial_scale_error = std::sqrt(std::max(0.0, cov(2, 2)));
  } else {
    fit.mu_s_error = fit.mu_2_error = fit.inertial_scale_error =
        std::numeric_limits<double>::infinity();
  }
  const double i_max = sorted.back();
  fit.friction_determined =
      fit.friction_converged && fit.mu_2 > fit.mu_s && fit.inertial_scale < 10.0 * i_max &&
      std::isfinite(fit.mu_s_error) && std::isfinite(fit.mu_2_error) &&
      std::isfinite(fit.inertial_scale_error) && fit.mu_s_error < fit.mu_s &&
      fit.mu_2_error < fit.mu_2 - fit.mu_s && fit.inertial_scale_error < fit.inertial_scale;

  // (RF2): phi = phi_max - a I.
  double i_bar = 0.0, phi_bar = 0.0;
  for (const auto& q : points) {
    i_bar += q.inertial_number / static_cast<double>(n);
    phi_bar += q.packing_fraction / static_cast<double>(n);
  }
  double sii = 0.0, sip = 0.0;
  for (const auto& q : points) {
    sii += (q.inertial_number - i_bar) * (q.inertial_number - i_bar);
    sip += (q.inertial_number - i_bar) * (q.packing_fraction - phi_bar);
  }
  if (!(sii > 0.0)) throw std::invalid_argument("fit_rheology: every point has the same I");
  const double slope = sip / sii;
  fit.phi_slope = -slope;
  fit.phi_max = phi_bar - slope * i_bar;
  double prss = 0.0;
  for (const auto& q : points) {
    const double e = q.packing_fraction - fit.phi_max + fit.phi_slope * q.inertial_number;
    prss += e * e;
  }
  const double ps2 = prss / static_cast<double>(n - 2);
  fit.phi_slope_error = std::sqrt(ps2 / sii);
  fit.phi_max_error = std::sqrt(ps2 * (1.0 / static_cast<double>(n) + i_bar * i_bar / sii));
  fit.phi_rms = std::sqrt(prss / static_cast<double>(n));
  return fit;
}

}  // namespace segrheo::dem
