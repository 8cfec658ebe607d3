// HookeHistory: the linear spring-dashpot contact with a tangential spring that remembers the shear
// displacement of the contact, and a Coulomb limit: LAMMPS's pair gran/hooke/history (written by
// Silbert and Grest for Silbert et al., PRE 64, 051302 (2001)), whose equations this follows
// term by term; the one deliberate difference is the default damping, chosen per pair.
//
// For grains i, j with radii r_i, r_j at x_i, x_j, d = x_i - x_j (nearest image), r = |d|,
// n = d / r, overlap delta = r_i + r_j - r > 0, relative velocity v = v_i - v_j:
//
//   v_n = v . n                                        normal relative velocity (< 0 approaching)
//   v_t = v - v_n n + n x (r_i w_i + r_j w_j)          slip velocity of the contact point    (HH1)
//   F_n = k_n delta - eta_n v_n                        normal force on i along n (may be < 0
//                                                      just before separation, as in LAMMPS) (HH2)
//   s  <- s + v_t dt, then s <- s - (s . n) n          shear displacement, kept in the tangent
//                                                      plane (optionally with |s| preserved)  (HH3)
//   F_t = -(k_t s + eta_t v_t)                         tangential force on i                  (HH4)
//   if |F_t| > mu |F_n|:  F_t <- F_t mu |F_n| / |F_t|, and s is reset so that (HH4) gives the
//                         rescaled force: s = (mu |F_n|/|F_t|)(s + eta_t v_t/k_t) - eta_t v_t/k_t
//                                                      Coulomb sliding                        (HH5)
//   force on i: F_n n + F_t; on j: -(F_n n + F_t); torques: -r_i n x F_t on i, -r_j n x F_t on j.
//
// The damping coefficients eta = m_eff gamma (force per velocity), with m_eff the reduced mass
// (the mobile grain's mass when its partner is frozen):
//   DampingMode::fixed_restitution (default): gamma_n from (SD5) of spring_dashpot.hpp for
//     the pair's m_eff, so that e_n is the same for S-S, S-L and L-L contacts and against the base;
//     eta_n = C(e) sqrt(k_n m_eff); gamma_t = (gamma_t_over_gamma_n) gamma_n.
//   DampingMode::lammps_convention: gamma_n, gamma_t fixed (1/time), eta = m_eff gamma, exactly as
//     gran/hooke/history does; e_n then depends on the pair's masses through (SD4).
// k_t = 2/7 k_n (Silbert et al.) makes the tangential oscillation of a sticking contact between
// spheres as fast as the normal one: the effective tangential mass is (2/7) m_eff.
#pragma once

#include <cmath>

#include "segrheo/dem/engine/vec3.hpp"

namespace segrheo::dem {

enum class DampingMode { fixed_restitution, lammps_convention };

struct HookeHistoryParameters {
  double k_n = 2.0e5;               // m_S g / d_S (Silbert et al. 2001)
  double k_t_over_k_n = 2.0 / 7.0;  // Silbert et al. 2001
  double friction = 0.5;            // mu, the Coulomb limit [paper]
  DampingMode damping = DampingMode::fixed_restitution;
  double restitution = 0.88;          // e_n of every pair (fixed_restitution) [paper]
  double gamma_t_over_gamma_n = 0.5;  // fixed_restitution; 0.5 is gran/hooke/history's default
  // lammps_convention only, 1/time: gamma_n = 51.43 gives e_n = 0.88 between two small grains by
  // (SD5); gamma_t = gamma_n / 2 is gran/hooke/history's default.
  double gamma_n = 51.43;
  double gamma_t = 0.5 * 51.43;
  // LAMMPS projects s onto the tangent plane, which shortens it slightly as the contact rolls;
  // true rotates it instead (the projection rescaled to the old length).
  bool preserve_shear_magnitude = false;

  // The gran/hooke/history settings "k_n k_t gamma_n gamma_t mu 1" with k_t = 2/7 k_n.
  static HookeHistoryParameters lammps(double k_n, double gamma_n, double gamma_t, double mu);
};

// What one contact contributes: the force on i (j gets -force) and n x F_t, from which the
// torques are -r_i n x F_t on i and -r_j n x F_t on j; and the overlap delta.
struct PairForce {
  Vec3 force;
  Vec3 n_cross_ft;
  double overlap = 0.0;
};

class HookeHistory {
 public:
  // Throws std::invalid_argument for k_n <= 0, k_t <= 0, mu < 0, e outside (0, 1], gamma < 0.
  explicit HookeHistory(const HookeHistoryParameters& parameters = {});

  [[nodiscard]] const HookeHistoryParameters& parameters() const { return parameters_; }
  [[nodiscard]] double k_n() const { return k_n_; }
  [[nodiscard]] double k_t() const { return k_t_; }
  // eta_n = m_eff gamma_n and eta_t = m_eff gamma_t for a pair of reduced mass m_eff.
  [[nodiscard]] double normal_damping(double m_eff) const {
    return fixed_restitution_ ? damping_per_sqrt_mass_ * std::sqrt(m_eff) : m_eff * gamma_n_;
  }
  [[nodiscard]] double tangential_damping(double m_eff) const {
    return gamma_t_ratio_ * normal_damping(m_eff) + m_eff * gamma_t_;
  }

  // One contact, (HH1)-(HH5). d = x_i - x_j (nearest image) with rsq = |d|^2 < (r_i + r_j)^2,
  // v_rel = v_i - v_j, w_sum = r_i w_i + r_j w_j. shear is the pair's history, advanced by dt
  // and kept in the tangent plane when update_history is true (false at setup, as in LAMMPS).
  PairForce evaluate(const Vec3& d, double rsq, double radius_sum, const Vec3& v_rel,
                     const Vec3& w_sum, double m_eff, double dt, bool update_history,
                     Vec3& shear) const {
    const double r = std::sqrt(rsq);
    const double r_inv = 1.0 / r;
    const Vec3 n = d * r_inv;
    const double v_n = dot(v_rel, n);
    const Vec3 v_t = v_rel - v_n * n + cross(n, w_sum);  // (HH1)

    const double eta_n = normal_damping(m_eff);
    const double eta_t = gamma_t_ratio_ * eta_n + m_eff * gamma_t_;
    const double f_n = k_n_ * (radius_sum - r) - eta_n * v_n;  // (HH2)

    if (update_history) shear += v_t * dt;  // (HH3)
    const double shear_length2 = norm2(shear);
    if (update_history) {
      shear -= dot(shear, n) * n;
      if (preserve_magnitude_) {
        const double projected2 = norm2(shear);
        if (projected2 > 0.0) shear *= std::sqrt(shear_length2 / projected2);
      }
    }
    Vec3 f_t = -(k_t_ * shear + eta_t * v_t);  // (HH4)

    const double f_t2 = norm2(f_t);
    const double f_max = mu_ * std::fabs(f_n);
    if (f_t2 > f_max * f_max) {  // (HH5)
      if (shear_length2 != 0.0) {
        const double scale = f_max / std::sqrt(f_t2);
        const Vec3 damping_part = (eta_t * inverse_k_t_) * v_t;
        shear = scale * (shear + damping_part) - damping_part;
        f_t *= scale;
      } else {
        f_t = Vec3{};
      }
    }
    return {f_n * n + f_t, cross(n, f_t), radius_sum - r};
  }

  // The energy stored in a contact's springs: k_n delta^2 / 2 + k_t |s|^2 / 2.
  [[nodiscard]] double elastic_energy(double overlap, const Vec3& shear) const {
    return 0.5 * k_n_ * overlap * overlap + 0.5 * k_t_ * norm2(shear);
  }

 private:
  HookeHistoryParameters parameters_;
  double k_n_, k_t_, inverse_k_t_, mu_;
  bool fixed_restitution_;
  double damping_per_sqrt_mass_;  // C(e) sqrt(k_n), so that eta_n = C sqrt(k_n m_eff) (SD5)
  double gamma_t_ratio_;          // gamma_t / gamma_n (fixed_restitution), else 0
  double gamma_n_, gamma_t_;      // fixed rates (lammps_convention), else 0
  bool preserve_magnitude_;
};

}  // namespace segrheo::dem
