#include "segrheo/model/reference_profile.hpp"

#include <algorithm>

namespace segrheo {

std::optional<double> half_bulk_height(const std::vector<double>& y,
                                       const std::vector<double>& phi) {
  if (phi.size() != y.size() || y.size() < 3) return std::nullopt;
  double top = 0.0;
  for (std::size_t b = 0; b < y.size(); ++b) {
    if (phi[b] > 0.0) top = std::max(top, y[b]);
  }
  double sum = 0.0;
  int n = 0;
  for (std::size_t b = 0; b < y.size(); ++b) {
    if (y[b] >= 0.2 * top && y[b] <= 0.6 * top) {
      sum += phi[b];
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  const double half = 0.5 * sum / n;
  // The first fall below half above the bulk band (the base's layering stays above half).
  for (std::size_t b = 1; b < y.size(); ++b) {
    if (y[b] > 0.6 * top && phi[b - 1] >= half && phi[b] < half) {
      return y[b - 1] + (y[b] - y[b - 1]) * (phi[b - 1] - half) / (phi[b - 1] - phi[b]);
    }
  }
  return std::nullopt;
}

}  // namespace segrheo
