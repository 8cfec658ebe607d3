#include "segrheo/dae/rate_jacobian.hpp"

namespace segrheo {

void RateJacobian::reset(std::size_t n, bool upper_part) {
  lower.assign(n, 0.0);
  diagonal.assign(n, 0.0);
  upper.assign(n, 0.0);
  row.assign(upper_part ? n : 0, 0.0);
  column.assign(upper_part ? n : 0, 0.0);
}

// With M = s I - J, row i of M x = r reads
//   m_l x_{i-1} + m_d x_i + m_u x_{i+1} - row_i sigma_{i+1} = r_i,  sigma_i = column_i x_i +
//   sigma_{i+1},
// with m_l = -lower_i, m_d = s - diagonal_i, m_u = -upper_i. From the top cell down, x_{i+1} and
// sigma_{i+1} are affine in x_i (x_{i+1} = alpha + beta x_i, sigma_{i+1} = sigma0 + tau x_i), so
// row i gives x_i affine in x_{i-1}; the bottom row has no x_{-1} and fixes x_0, and the rest
// follows upwards.
ShiftedJacobianFactor::ShiftedJacobianFactor(double shift, const RateJacobian& jacobian)
    : jacobian_(jacobian) {
  const std::size_t n = jacobian.diagonal.size();
  const bool coupled = jacobian.has_upper_part();
  beta_.assign(n, 0.0);
  tau_.assign(n, 0.0);
  inverse_pivot_.assign(n, 0.0);
  sigma_.assign(n, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    double pivot = shift - jacobian.diagonal[i];
    if (i + 1 < n) {
      pivot -= jacobian.upper[i] * beta_[i + 1];
      if (coupled) pivot -= jacobian.row[i] * tau_[i + 1];
    }
    inverse_pivot_[i] = 1.0 / pivot;
    beta_[i] = i > 0 ? jacobian.lower[i] * inverse_pivot_[i] : 0.0;
    if (coupled) tau_[i] = (jacobian.column[i] + (i + 1 < n ? tau_[i + 1] : 0.0)) * beta_[i];
  }
}

void ShiftedJacobianFactor::solve(std::vector<double>& x) const {
  const std::size_t n = x.size();
  const bool coupled = jacobian_.has_upper_part();
  // Downwards: x holds alpha_i, sigma_ holds sigma0_i.
  for (std::size_t i = n; i-- > 0;) {
    double rhs = x[i];
    if (i + 1 < n) {
      rhs += jacobian_.upper[i] * x[i + 1];
      if (coupled) rhs += jacobian_.row[i] * sigma_[i + 1];
    }
    x[i] = rhs * inverse_pivot_[i];
    if (coupled)
      sigma_[i] = (jacobian_.column[i] + (i + 1 < n ? tau_[i + 1] : 0.0)) * x[i] +
                  (i + 1 < n ? sigma_[i + 1] : 0.0);
  }
  // Upwards: x_i = alpha_i + beta_i x_{i-1}.
  for (std::size_t i = 1; i < n; ++i) x[i] += beta_[i] * x[i - 1];
}

}  // namespace segrheo
