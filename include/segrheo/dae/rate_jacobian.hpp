// RateJacobian: the Jacobian dF/dy of the quasi-steady rate y' = F(y), tridiagonal plus a strictly
// upper part of rank one,
//   J_ij = T_ij + row_i column_j   (j > i),
// which is what a pressure summed from the surface down gives when the species differ in density
// (docs/design-composition.md, "Density differences"): the face flux J_k depends on every cell
// above face k with one weight per cell. Equal densities leave row and column empty (T alone).
// ShiftedJacobianFactor solves (s I - J) x = r in O(N): an elimination from the surface down, in
// which the running sum sigma_i = sum_{j >= i} column_j x_j is carried beside x (the 2 x 2 block
// Thomas algorithm of the design note, reduced to scalars).
#pragma once

#include <vector>

namespace segrheo {

struct RateJacobian {
  // Row i: lower[i] at column i - 1, diagonal[i] at i, upper[i] at i + 1.
  std::vector<double> lower, diagonal, upper;
  // The strictly upper rank-one part; both empty when there is none.
  std::vector<double> row, column;

  [[nodiscard]] bool has_upper_part() const { return !row.empty(); }
  // n rows of zeros, with or without the upper part.
  void reset(std::size_t n, bool upper_part);
};

class ShiftedJacobianFactor {
 public:
  // Factors s I - J (no pivoting: the matrices here are column diagonally dominant, weighted by the
  // cell widths, for which elimination in either order is stable).
  ShiftedJacobianFactor(double shift, const RateJacobian& jacobian);
  // x = (s I - J)^-1 b, in place.
  void solve(std::vector<double>& x) const;

 private:
  const RateJacobian& jacobian_;
  // x_i = alpha_i + beta_i x_{i-1}; sigma_i = sigma0_i + tau_i x_{i-1}; the pivots inverted.
  std::vector<double> beta_, tau_, inverse_pivot_;
  mutable std::vector<double> sigma_;
};

}  // namespace segrheo
