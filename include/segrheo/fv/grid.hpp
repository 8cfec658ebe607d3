// Grid: cell-centred finite volumes on the depth coordinate [0, h].
//   uniform:    faces y_j = h j / N
//   clustered:  faces y_j = h tanh(beta j / N) / tanh(beta), cells shrink towards the free surface
//               (where the cell Peclet number grows like 1/(h - y): docs/theory.md,
//               "Transient problem");
//               the ratio of the base cell to the surface cell is cosh^2(beta).
// Cell i spans [y_i, y_{i+1}]; its centre is the midpoint. No closure is evaluated at y = h.
#pragma once

#include <string>
#include <vector>

namespace segrheo {

class Grid {
 public:
  enum class Kind { uniform, clustered };

  Grid(Kind kind, int cells, double height, double stretching = 2.0);  // throws invalid_argument
  static Kind parse(const std::string& name);

  [[nodiscard]] int cells() const { return static_cast<int>(centres_.size()); }
  [[nodiscard]] double height() const { return height_; }
  [[nodiscard]] const std::vector<double>& faces() const { return faces_; }      // N + 1
  [[nodiscard]] const std::vector<double>& centres() const { return centres_; }  // N
  [[nodiscard]] const std::vector<double>& widths() const { return widths_; }    // N
  // Distance between the centres either side of interior face j (1 <= j <= N - 1).
  [[nodiscard]] double centre_spacing(int face) const {
    return centres_[face] - centres_[face - 1];
  }

 private:
  double height_;
  std::vector<double> faces_, centres_, widths_;
};

}  // namespace segrheo
