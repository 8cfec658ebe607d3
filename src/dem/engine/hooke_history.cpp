#include "segrheo/dem/engine/hooke_history.hpp"

#include <stdexcept>
#include <string>

#include "segrheo/dem/engine/spring_dashpot.hpp"

namespace segrheo::dem {
namespace {

void require(bool ok, const std::string& what, double value, const std::string& constraint) {
  if (!ok) {
    throw std::invalid_argument("HookeHistory: " + what + " = " + std::to_string(value) +
                                ". Violated constraint: " + constraint);
  }
}

}  // namespace

HookeHistoryParameters HookeHistoryParameters::lammps(double k_n, double gamma_n, double gamma_t,
                                                      double mu) {
  HookeHistoryParameters p;
  p.k_n = k_n;
  p.damping = DampingMode::lammps_convention;
  p.gamma_n = gamma_n;
  p.gamma_t = gamma_t;
  p.friction = mu;
  return p;
}

HookeHistory::HookeHistory(const HookeHistoryParameters& parameters)
    : parameters_(parameters),
      k_n_(parameters.k_n),
      k_t_(parameters.k_t_over_k_n * parameters.k_n),
      inverse_k_t_(1.0 / k_t_),
      mu_(parameters.friction),
      fixed_restitution_(parameters.damping == DampingMode::fixed_restitution),
      damping_per_sqrt_mass_(0.0),
      gamma_t_ratio_(0.0),
      gamma_n_(0.0),
      gamma_t_(0.0),
      preserve_magnitude_(parameters.preserve_shear_magnitude) {
  const HookeHistoryParameters& p = parameters;
  require(p.k_n > 0.0 && std::isfinite(p.k_n), "k_n", p.k_n, "k_n > 0");
  require(p.k_t_over_k_n > 0.0 && std::isfinite(p.k_t_over_k_n), "k_t_over_k_n", p.k_t_over_k_n,
          "k_t_over_k_n > 0");
  require(p.friction >= 0.0 && std::isfinite(p.friction), "friction", p.friction, "mu >= 0");
  if (fixed_restitution_) {
    require(p.restitution > 0.0 && p.restitution <= 1.0, "restitution", p.restitution,
            "0 < e <= 1");
    require(p.gamma_t_over_gamma_n >= 0.0 && std::isfinite(p.gamma_t_over_gamma_n),
            "gamma_t_over_gamma_n", p.gamma_t_over_gamma_n, "gamma_t_over_gamma_n >= 0");
    // (SD5) at m_eff = 1 is C(e) sqrt(k_n); at any other m_eff, eta_n = m_eff gamma_n(m_eff)
    // = C(e) sqrt(k_n) sqrt(m_eff).
    damping_per_sqrt_mass_ = damping_rate_for_restitution(p.restitution, p.k_n, 1.0);
    gamma_t_ratio_ = p.gamma_t_over_gamma_n;
  } else {
    require(p.gamma_n >= 0.0 && std::isfinite(p.gamma_n), "gamma_n", p.gamma_n, "gamma_n >= 0");
    require(p.gamma_t >= 0.0 && std::isfinite(p.gamma_t), "gamma_t", p.gamma_t, "gamma_t >= 0");
    gamma_n_ = p.gamma_n;
    gamma_t_ = p.gamma_t;
  }
}

}  // namespace segrheo::dem
