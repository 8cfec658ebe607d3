// AlphaProfile: the concentration dependence of the net upward force, alpha(f), with
// alpha0 = m_N / m_L - 1 (the paper, Eqs. 5-7):
//   constant   alpha = alpha0
//   linear     alpha = alpha0 (1 - f)
//   quadratic  alpha = alpha0 (1 - f)(1 + k f)   (the paper's choice)
// alpha >= 0 on [0, 1] requires alpha0 >= 0 and, for the quadratic form, k >= -1.
#pragma once

#include <string>

#include "segrheo/closures/parameters.hpp"

namespace segrheo {

class AlphaProfile {
 public:
  enum class Kind { constant, linear, quadratic };

  AlphaProfile(Kind kind, double alpha0, double k);
  [[nodiscard]] ValueDerivative operator()(double f) const;
  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] double alpha0() const { return alpha0_; }
  [[nodiscard]] double k() const { return k_; }

  static Kind parse(const std::string& name);  // throws std::invalid_argument

 private:
  Kind kind_;
  double alpha0_;
  double k_;  // 0 unless quadratic
};

}  // namespace segrheo
