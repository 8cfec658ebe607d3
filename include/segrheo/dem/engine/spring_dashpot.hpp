// Closed forms of the linear spring-dashpot contact (head-on, no friction), in LAMMPS's convention
// where the damping rate gamma (1/time) multiplies the reduced mass m_eff = m_i m_j / (m_i + m_j):
//
//   m_eff d2(delta)/dt2 = -k delta - m_eff gamma d(delta)/dt                                  (SD1)
//
// for the overlap delta(t) = r_i + r_j - |x_i - x_j|. From delta(0) = 0, delta'(0) = v0 > 0 the
// underdamped solution is
//
//   delta(t) = (v0 / omega) exp(-gamma t / 2) sin(omega t),  omega = sqrt(k/m_eff - gamma^2/4)
//   (SD2)
//
// The grains separate when delta returns to zero, at the contact time
//
//   t_c = pi / omega                                                                          (SD3)
//
// with delta'(t_c) = -v0 exp(-gamma t_c / 2): the normal coefficient of restitution is
//
//   e = exp(-pi gamma / (2 omega))                                                            (SD4)
//
// (the force is slightly attractive just before separation; like LAMMPS, the contact law keeps it,
// so (SD4) is exact). Inverting (SD4): ln e = -pi gamma / (2 omega), i.e.
// omega^2 = pi^2 gamma^2 / (4 ln^2 e); equating with k/m_eff - gamma^2/4 and solving for gamma:
//
//   gamma = -2 ln(e) sqrt(k / m_eff) / sqrt(pi^2 + ln^2 e)                                    (SD5)
//
// so a fixed e needs gamma proportional to m_eff^(-1/2): with one fixed gamma (LAMMPS), e drifts
// with the pair's masses. Silbert et al., PRE 64, 051302 (2001) write the same law for equal
// grains; their k_n = 2e5 with gamma_n = 50 gives, by (SD4) with m_eff = 1/2, e = 0.883. With
// (SD5), omega = sqrt(k/m_eff) pi / sqrt(pi^2 + ln^2 e) and t_c = sqrt(m_eff/k) sqrt(pi^2 + ln^2
// e).
#pragma once

namespace segrheo::dem {

// gamma of (SD5), 1/time. Throws std::invalid_argument unless 0 < e <= 1, k > 0, m_eff > 0.
double damping_rate_for_restitution(double restitution, double k, double m_eff);
// e of (SD4). Throws std::invalid_argument for an overdamped contact (gamma^2/4 >= k/m_eff).
double restitution_for_damping_rate(double gamma, double k, double m_eff);
// t_c of (SD3). Throws std::invalid_argument for an overdamped contact.
double contact_time(double gamma, double k, double m_eff);
// m_i m_j / (m_i + m_j).
constexpr double reduced_mass(double m_i, double m_j) { return m_i * m_j / (m_i + m_j); }

}  // namespace segrheo::dem
