#include "segrheo/dem/engine/spring_dashpot.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace segrheo::dem {
namespace {

double damped_frequency(double gamma, double k, double m_eff) {
  if (!(k > 0.0) || !(m_eff > 0.0) || !(gamma >= 0.0)) {
    throw std::invalid_argument("spring-dashpot: k = " + std::to_string(k) + ", m_eff = " +
                                std::to_string(m_eff) + ", gamma = " + std::to_string(gamma) +
                                ". Violated constraint: k > 0, m_eff > 0, gamma >= 0");
  }
  const double omega2 = k / m_eff - 0.25 * gamma * gamma;  // (SD2)
  if (!(omega2 > 0.0)) {
    throw std::invalid_argument("spring-dashpot: gamma = " + std::to_string(gamma) +
                                " is overdamped. Violated constraint: gamma^2/4 < k/m_eff");
  }
  return std::sqrt(omega2);
}

}  // namespace

double damping_rate_for_restitution(double restitution, double k, double m_eff) {
  if (!(restitution > 0.0 && restitution <= 1.0) || !(k > 0.0) || !(m_eff > 0.0)) {
    throw std::invalid_argument("spring-dashpot: e = " + std::to_string(restitution) + ", k = " +
                                std::to_string(k) + ", m_eff = " + std::to_string(m_eff) +
                                ". Violated constraint: 0 < e <= 1, k > 0, m_eff > 0");
  }
  const double ln_e = std::log(restitution);
  return -2.0 * ln_e * std::sqrt(k / m_eff) /
         std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);  // (SD5)
}

double restitution_for_damping_rate(double gamma, double k, double m_eff) {
  const double omega = damped_frequency(gamma, k, m_eff);
  return std::exp(-std::numbers::pi * gamma / (2.0 * omega));  // (SD4)
}

double contact_time(double gamma, double k, double m_eff) {
  return std::numbers::pi / damped_frequency(gamma, k, m_eff);  // (SD3)
}

}  // namespace segrheo::dem
